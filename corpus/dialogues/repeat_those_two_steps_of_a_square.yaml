name: repeat those two steps of a square
tags: [act_repeat, act_instruction, move, turn]
world: office
turns:
  - "go forward 2 meters and turn right"
  - "repeat those two steps"
  - "that's it"
replies:
  - {turn: 1, match: 'Added steps 1-2: move forward 2 m; turn 90° right'}
  - {turn: 2, match: 'Added steps 3-4: move forward 2 m; turn 90° right'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(2, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
