name: begin again after corrections in feet
tags: [act_restart]
world: office
turns:
  - "go forward 3 feet"
  - "no, 4 feet"
  - "turn left 45 degrees"
  - "hmm, this is getting messy, let's begin again"
  - "back up 2 feet"
  - "turn right"
  - "ok, that's the whole task"
replies:
  - {turn: 2, match: 'Changed step 1: move forward 0\.91 m'}
  - {turn: 4, match: 'Started (over|a new task)'}
  - {turn: 5, match: 'Added step 1: move back 0\.61 m'}
  - {turn: 6, match: 'Added step 2: turn 90° right\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
