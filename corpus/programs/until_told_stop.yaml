about: 'Told: forward until the person says "stop" 3 s into the run.'
program: until_told_stop.ig
tags: [do_until, told, say, run]
traces:
  - input: [false, false, true]
    ends: terminated
    vertex: 3
    actions: ['Move(1, 0, 0, 0.5, 0.5)', 'Move(1, 0, 0, 0.5, 0.5)', 'Move(1, 0, 0, 0.5, 0.5)', 'Say("stopped")']
  - input: [false, false]
    ends: waiting
    vertex: 1
    actions: ['Move(1, 0, 0, 0.5, 0.5)', 'Move(1, 0, 0, 0.5, 0.5)']
run:
  world: office
  status: terminated
  vertex: 3
  said: ["stopped"]
  near: {point: [2.98, 5.25], within: 0.3}  # driving on through each repetition: ~1.5 m in 3 s at 0.5 m/s
  tells: [[3.0, "stop"]]
