# '@4 stop' is said 4 s into the run: Told("stop") holds and the task goes on to its end.
name: until I tell you to stop
tags: [do_until, told, run]
world: office
turns:
  - "move forward until I tell you to stop"
  - "that's all"
  - "@4 stop"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: move forward until you say "stop"\.'}
  - {turn: 3, match: 'I''ll hear that 4 s into the run'}
  - {turn: 4, match: 'terminated at the end'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {point: [3.0, 5.25], within: 0.6}
