name: a pause inside a number
tags: [noise, numbers, turn, feet_degrees]
world: office
turns:
  - "turn right um forty <pause 0.3> five degrees"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 45° right\.'}
program: |
  P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
