about: 'Twelve meters east, but the hallway ends after nine: the Move is blocked and the action fails.'
program: blocked_by_the_wall.ig
tags: [move, run]
traces:
  - input: []
    ends: terminated
    vertex: 3
    actions: ['Move(12, 0, 0, 0.5, 0.5)', 'Say("made it")']
run:
  world: office
  status: action_failed
  vertex: 1
  said: []
  near: {point: [10.27, 5.25], within: 0.2}
