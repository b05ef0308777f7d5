name: how far back up
tags: [hole_distance, move, numbers]
world: office
turns:
  - "back up"
  - "uh half a meter"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move back'}
  - {turn: 2, match: 'Step 1 is now: move back 0\.5 m\.'}
program: |
  P(V(1, do Move(-0.5, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
