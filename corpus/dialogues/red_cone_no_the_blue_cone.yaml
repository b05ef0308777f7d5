name: red cone no the blue cone
tags: [selfcorrection, do_until, visible, turn]
world: office
turns:
  - "turn left until you see the red cone, no, the blue cone"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn left until I see the blue cone\.'}
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, end)
  ::nil)
