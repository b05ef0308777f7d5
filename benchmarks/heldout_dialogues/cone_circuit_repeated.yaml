name: cone circuit repeated
tags: [act_instruction, act_repeat, act_finish]
world: office
turns:
  - "go to the red cone"
  - "wait 2 seconds"
  - "go to the blue cone"
  - "wait 2 seconds"
  - "repeat steps 1 to 4"
  - "that's all"
replies:
  - {turn: 5, match: 'Added steps 5-8'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Navigate("blue cone") then 4)
  ::V(4, do Wait(2) then 5)
  ::V(5, do Navigate("red cone") then 6)
  ::V(6, do Wait(2) then 7)
  ::V(7, do Navigate("blue cone") then 8)
  ::V(8, do Wait(2) then 9)
  ::V(9, end)
  ::nil)
