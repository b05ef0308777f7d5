name: undo everything
tags: [undo, turn, photo]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "undo"
  - "undo"
  - "undo"
replies:
  - {turn: 4, match: 'Undone: took out step 1 \(turn 90° left\)\.'}
  - {turn: 5, match: 'There is nothing to undo\.'}
program: null
