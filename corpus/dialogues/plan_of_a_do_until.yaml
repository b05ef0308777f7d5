name: plan of a do until
tags: [read_back, do_until, visible, photo]
world: office
turns:
  - "go forward until you see the barista"
  - "take a picture"
  - "read it back"
replies:
  - {turn: 3, match: '1\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("barista") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
