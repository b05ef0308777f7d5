name: save this as patrol
tags: [named_task, reuse, navigate, run]
world: office
turns:
  - "go to the kitchen"
  - "then go to the lab"
  - "done"
  - "save this as patrol"
  - "start over"
  - "say starting"
  - "patrol"
  - "say finished"
  - "done"
  - "go"
replies:
  - {turn: 4, match: 'Saved ''patrol'''}
  - {turn: 7, match: 'Using your task ''patrol''\.'}
program: |
  P(V(1, do Say("starting") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, do Say("finished") then 5)
  ::V(5, end)
  ::nil)
tasks: ['patrol']
run:
  world: office
  status: terminated
  vertex: 5
  said: ["starting", "finished"]
  photos: 0
  near: {landmark: "lab", within: 0.5}
