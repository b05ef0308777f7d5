name: twenty five feet
tags: [numbers, move, feet_degrees, run]
world: office
turns:
  - "move forward twenty five feet"
  - "done"
  - "go"
replies:
  - {turn: 1, match: 'Added step 1: move forward 7\.62 m\.'}
program: |
  P(V(1, do Move(7.62, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
run:
  world: office
  status: terminated
  vertex: 2
  near: {point: [9.12, 5.25], within: 0.2}
