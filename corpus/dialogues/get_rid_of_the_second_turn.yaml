name: get rid of the second turn
tags: [act_delete, turn, ordinal, feet]
world: office
turns:
  - "head to the kitchen"
  - "turn left"
  - "go forward 3 feet"
  - "turn right"
  - "say coffee is here"
  - "get rid of the second turn"
  - "that's the task"
replies:
  - {turn: 6, match: 'Deleted step 4 \(turn 90° right\)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(0.9144, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Say("coffee is here") then 5)
  ::V(5, end)
  ::nil)
