name: how far in feet
tags: [hole_distance, move, feet_degrees, photo]
world: office
turns:
  - "go straight"
  - "five feet"
  - "and take a picture"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move forward 1\.52 m\.'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
