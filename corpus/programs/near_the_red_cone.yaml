about: 'Stop: forward until within a meter of the red cone, then wait and take a picture.'
program: near_the_red_cone.ig
tags: [do_until, stop_cond, wait, photo, run]
traces:
  - input: [true]
    ends: terminated
    vertex: 4
    actions: ['Move(1, 0, 0, 0.5, 0.5)', 'Wait(2)', 'Photo()']
run:
  world: office
  status: terminated
  vertex: 4
  photos: 1
  near: {landmark: "red cone", within: 1.05}
