name: hard hats photo
tags: [run, navigate, photo, say]
world: office
turns:
  - "go to the helmets"
  - "take a picture"
  - "say found them"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("hard hats") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("found them") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: ["found them"]
  photos: 1
  near: {landmark: "hard hats", within: 0.8}
