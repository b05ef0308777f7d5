name: within a meter of the red cone
tags: [do_until, stop_cond, run, numbers]
world: office
turns:
  - "go forward until you are within one meter of the red cone"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 1 m of the red cone\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "red cone") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {landmark: "red cone", within: 1.05}
