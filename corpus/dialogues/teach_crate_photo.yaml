# The issue's first scripted session: a DoUntil, then a photo, then the end.
name: teach crate photo
tags: [do_until, photo, end]
world: office
turns:
  - go forward until you see the crate
  - then take a picture
  - that's all
replies:
  - {turn: 1, match: "What should I do next\\?"}
  - {turn: 3, match: 'Done: that is the whole task \(2 steps\)\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
