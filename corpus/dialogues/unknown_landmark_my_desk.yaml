name: unknown landmark my desk
tags: [hole_landmark, navigate, photo]
world: office
turns:
  - "go to my desk and take a picture"
  - "the office"
  - "done"
replies:
  - {turn: 1, match: 'I don''t know a'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
