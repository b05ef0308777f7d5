name: water bottle loop then cone fork
tags: [act_instruction, loop, if, turn, move]
world: office
turns:
  - "go forward until you see the water bottle"
  - "if you see the red cone, turn left, otherwise turn right"
  - "then go forward 1 metre"
  - "ok that's the whole route"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I see the water bottle'}
  - {turn: 3, match: 'Added step 5: move forward 1 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
  V(2, if Visible("red cone") then 3 else 4)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
  ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
  ::V(6, end)
  ::nil)
