name: twelve inches
tags: [do, move, numbers]
world: office
turns:
  - "move forward twelve inches"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 0\.3 m\.'}
program: |
  P(V(1, do Move(0.3048, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
