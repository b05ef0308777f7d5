name: the person in the kitchen
tags: [navigate, say, run]
world: office
turns:
  - "go to the person in the kitchen"
  - "and say good morning"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("barista") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: ["good morning"]
  near: {landmark: "barista", within: 0.8}
