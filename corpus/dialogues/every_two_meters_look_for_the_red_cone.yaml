name: every two meters look for the red cone
tags: [do_until, visible]
world: office
turns:
  - "every two meters look for the red cone"
  - "done"
replies:
  - {turn: 1, match: 'Move 2 m until see red cone'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
  V(2, end)
  ::nil)
