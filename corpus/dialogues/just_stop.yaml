# A bare "stop" during a step that is not listening for it stops the run there.
name: just stop
tags: [run, run_stop, move]
world: office
turns:
  - "go forward five meters"
  - "done"
  - "@3 stop"
  - "go"
replies:
  - {turn: 4, match: 'interrupted at step 1: the teacher said stop'}
program: |
  P(V(1, do Move(5, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: interrupted
  vertex: 1
  said: []
  photos: 0
  near: {point: [2.9, 5.25], within: 0.2}
