name: a vertical tab
tags: [bad_input, move]
world: office
turns:
  - "go forward\x0b two meters"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 2 m\.'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
