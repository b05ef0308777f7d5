name: every two meters look for the red cone
tags: [do_until, visible]
world: office
turns:
  - "every two meters look for the red cone"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I see the red cone\.'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
  V(2, end)
  ::nil)
