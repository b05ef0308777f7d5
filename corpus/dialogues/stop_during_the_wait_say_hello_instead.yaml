name: stop during the wait say hello instead
tags: [run, run_stop, wait, say]
world: office
turns:
  - "wait thirty seconds"
  - "then say bye"
  - "done"
  - "@5 stop, say hello instead"
  - "go"
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Say("bye") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: ["hello", "bye"]
  photos: 0
