name: wait then say
tags: [run, wait, say]
world: office
turns:
  - "wait three seconds"
  - "say ready"
  - "that's it"
  - "go"
program: |
  P(V(1, do Wait(3) then 2),
  V(2, do Say("ready") then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 3
  said: ["ready"]
  photos: 0
