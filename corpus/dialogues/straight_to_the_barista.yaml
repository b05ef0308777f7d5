name: straight to the barista
tags: [run, navigate, say]
world: coffee
turns:
  - "go to the barista"
  - "say \"A latte for me, thank you\""
  - "that's all"
  - "go"
program: |
  P(V(1, do Navigate("landmark[3]") then 2),
  V(2, do Say("A latte for me, thank you") then 3)
  ::V(3, end)
  ::nil)
run:
  world: coffee
  status: terminated
  vertex: 3
  said: ["A latte for me, thank you"]
  photos: 0
  near: {landmark: "landmark[3]", within: 0.8}
