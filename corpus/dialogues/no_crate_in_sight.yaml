# From the start the crate is hidden by the office wall: Visible is false and the else branch runs.
name: no crate in sight
tags: [if, visible, say, photo, run]
world: office
turns:
  - "if you see the crate take a picture"
  - "otherwise say no crate here"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the crate\?'}
  - {turn: 2, match: 'Added step 3 \(if I don''t see the crate\): say "no crate here"\.'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Say("no crate here") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: ["no crate here"]
  photos: 0
