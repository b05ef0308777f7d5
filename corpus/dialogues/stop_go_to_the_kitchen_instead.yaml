name: stop go to the kitchen instead
tags: [run, run_stop, navigate, say]
world: office
turns:
  - "go to the lab"
  - "say I am in the lab"
  - "done"
  - "@5 stop, go to the kitchen instead"
  - "go"
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("I am in the lab") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: ["I am in the lab"]
  photos: 0
  near: {landmark: "kitchen", within: 0.5}
