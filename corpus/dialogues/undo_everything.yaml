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
  - {turn: 4, match: 'Undone\. What should I do first\?'}
  - {turn: 5, match: 'There is nothing to undo\.'}
program: null
