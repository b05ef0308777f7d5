name: zero point seven five
tags: [numbers, move]
world: office
turns:
  - "go forward zero point seven five meters"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.75 m\.'}
program: |
  P(V(1, do Move(0.75, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
