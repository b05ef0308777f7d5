name: make the turn a left one keeps the until
tags: [edits_change_not_add, direction, do_until, visible, turn]
world: office
turns:
  - "turn right until you see the blue cone"
  - "make the turn a left one"
  - "done"
replies:
  - {turn: 2, match: 'step 1: turn right until I see the blue cone → turn left until I see the blue cone'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, end)
  ::nil)
