# A loop written with a goto: a meter at a time, looking for something in front after each meter.
# The last meter starts 0.95 m from the end wall of the hallway, so the robot is blocked (action_failed), as taught.
name: meter by meter to the wall
tags: [if, obstacle, goto, end, run]
world: office
turns:
  - "move forward one meter. if there's something in front of you, stop. otherwise go back to step one."
  - "done"
  - "go"
replies:
  - {turn: 3, match: 'an action failed at step 1: Move failed: blocked'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, if Obstacle(0.5) then 4 else 3)
  ::V(3, goto 1)
  ::V(4, end)
  ::nil)
run:
  world: office
  status: action_failed
  vertex: 1
  said: []
  photos: 0
  near: {point: [10.2, 5.25], within: 0.3}
