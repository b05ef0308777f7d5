name: make the second turn a right one
tags: [act_replace, turn, ordinal]
world: office
turns:
  - "turn left"
  - "go forward 2 metres"
  - "turn left"
  - "go forward 2 metres"
  - "make the second turn a right one"
  - "finished"
replies:
  - {turn: 5, match: '(Replaced|Changed) step 3: turn 90° left → turn 90° right'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
