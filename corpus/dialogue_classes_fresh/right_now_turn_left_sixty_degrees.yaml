# The leading "right" is a discourse word: one left turn is added, no right turn.
name: right now turn left sixty degrees
tags: [reading, discourse_word, british, turn, degrees]
world: office
turns:
  - "go to the hallway"
  - "right, now turn left sixty degrees"
  - "that's it"
replies:
  - {turn: 2, match: 'Added step 2: turn 60° left'}
  - {turn: 2, match: '^(?![\s\S]*(Added steps|turn 90° right))'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, 1.0472, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
