name: actually make it ten feet
tags: [make_it, correction, move, feet_degrees]
world: office
turns:
  - "move forward three feet"
  - "actually make it ten feet"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.91 m\.'}
  - {turn: 2, match: 'Changed step 1: move forward 0\.91 m → move forward 3\.05 m\.'}
program: |
  P(V(1, do Move(3.048, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
