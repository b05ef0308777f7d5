name: a quarter of a meter
tags: [numbers, move]
world: office
turns:
  - "move forward a quarter of a meter"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.25 m\.'}
program: |
  P(V(1, do Move(0.25, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
