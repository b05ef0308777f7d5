# "the second move" is the second forward move, step 3 in the plan's numbering, and the reply says so.
name: make the second move three feet
tags: [numbering_and_replies, act_correct, ordinal, feet, move, turn]
world: office
turns:
  - "go forward 1 metre"
  - "turn left"
  - "go forward 1 metre"
  - "make the second move 3 feet"
  - "done"
replies:
  - {turn: 4, match: 'Changed step 3: move forward 1 m → move forward 0\.91 m'}
  - {turn: 4, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(0.9144, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
