about: 'A never-true until: the shovel is behind the hallway wall, so the turn goes on until the 20 s budget.'
program: never_sees_the_shovel.ig
tags: [do_until, visible, turn, run]
traces:
  - input: [false, false, true]
    ends: terminated
    vertex: 3
    actions: ['Move(0, 0, 0.2618, 0.5, 0.5)', 'Move(0, 0, 0.2618, 0.5, 0.5)', 'Move(0, 0, 0.2618, 0.5, 0.5)', 'Photo()']
run:
  world: office
  status: budget
  vertex: 1
  photos: 0
  near: {point: [1.5, 5.25], within: 0.1}
  max_time: 20
