# The storeroom is walled off: Navigate finds no path and the action fails.
name: no way into the storeroom
tags: [run, navigate]
world: office
turns:
  - "go to the storeroom"
  - "and take a picture"
  - "done"
  - "go"
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
run:
  world: office
  status: action_failed
  vertex: 1
  said: []
  photos: 0
