name: the turn should go left keeps the blue cone
tags: [edits_change_not_add, direction, do_until, visible, turn]
world: office
turns:
  - "turn right until you see the blue cone"
  - "take a photo"
  - "the turn should go left, not right"
  - "done"
replies:
  - {turn: 3, match: 'step 1: turn right until I see the blue cone → turn left until I see the blue cone'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
