about: 'Obstacle: driving east from the start stops in front of the hallway end wall (face at x = 10.45).'
program: hallway_wall.ig
tags: [do_until, obstacle, say, run]
traces:
  - input: [false, true]
    ends: terminated
    vertex: 3
    actions: ['Move(1, 0, 0, 0.5, 0.5)', 'Move(1, 0, 0, 0.5, 0.5)', 'Say("wall ahead")']
run:
  world: office
  status: terminated
  vertex: 3
  said: ["wall ahead"]
  photos: 0
  near: {point: [9.9, 5.25], within: 0.3}
