name: unknown landmark sofa
tags: [hole_landmark, navigate, run]
world: office
turns:
  - "go to the sofa"
  - "the kitchen"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'I don''t know a sofa here\. I know: barista, coffee machine, red cone, crate, water bottle, charging dock, hard hats, shovel, blue cone, door, kitchen, lab, office, hallway, storeroom, home, kitchen door, lab door, office door\.'}
  - {turn: 2, match: 'Step 1 is now: go to the kitchen\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {landmark: "kitchen", within: 0.5}
