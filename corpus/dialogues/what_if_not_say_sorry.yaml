name: what if not say sorry
tags: [hole_else, if, visible, photo, say]
world: office
turns:
  - "if you see the shovel take a picture"
  - "say sorry"
  - "that's all"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the shovel\?'}
  - {turn: 2, match: 'Added step 3 \(if I don''t see the shovel\): say "sorry"\.'}
program: |
  P(V(1, if Visible("shovel") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Say("sorry") then 4)
  ::V(4, end)
  ::nil)
