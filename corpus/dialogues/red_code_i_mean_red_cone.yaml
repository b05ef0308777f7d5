name: red code i mean red cone
tags: [selfcorrection, navigate, run]
world: office
turns:
  - "go to the red code, I mean the red cone"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: go to the red cone\.'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  near: {landmark: "red cone", within: 0.8}
