name: cannot run yet
tags: [run, hole_distance, move]
world: office
turns:
  - "move forward"
  - "go"
  - "two meters"
  - "try it"
replies:
  - {turn: 2, match: 'I can''t run it yet: How far should I move forward, or until what\?'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  said: []
  photos: 0
  near: {point: [3.5, 5.25], within: 0.1}
