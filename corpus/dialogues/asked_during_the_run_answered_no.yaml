name: asked during the run answered no
tags: [run, run_asked, asked, if, say, navigate]
world: office
turns:
  - "if the coffee is ready go to the kitchen"
  - "otherwise say I will wait"
  - "done"
  - "go"
  - "no"
program: |
  P(V(1, if Asked("is the coffee ready?") then 2 else 3),
  V(2, do Navigate("kitchen") then 4)
  ::V(3, do Say("I will wait") then 4)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 4
  said: ["I will wait"]
  photos: 0
  near: {point: [1.5, 5.25], within: 0.1}
