name: unknown landmark fridge
tags: [hole_landmark, do_until, turn, visible]
world: office
turns:
  - "turn left until you see the fridge"
  - "the coffee machine"
  - "done"
replies:
  - {turn: 1, match: 'I don''t know a fridge here\.'}
  - {turn: 2, match: 'Step 1 is now: turn left until I see the coffee machine\.'}
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("coffee machine") then 2),
  V(2, end)
  ::nil)
