name: let me see the source of a crate search
tags: [act_show]
world: office
turns:
  - "drive forward until you see the crate"
  - "take a picture"
  - "let me see the source"
  - "that's everything"
replies:
  - {turn: 3, match: 'P\(V\(1, '}
  - {turn: 3, match: 'until Visible\("crate"\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
