name: the blue cone not the red one
tags: [edits_change_not_add, landmark, do_until, visible]
world: office
turns:
  - "drive forward until you see the red cone"
  - "actually the blue cone, not the red one"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 1: move forward until I see the red cone → move forward until I see the blue cone'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, end)
  ::nil)
