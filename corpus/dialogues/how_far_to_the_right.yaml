name: how far to the right
tags: [hole_distance, move, feet_degrees]
world: office
turns:
  - "move over to your right"
  - "three feet"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move to the right, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move right 0\.91 m\.'}
program: |
  P(V(1, do Move(0, -0.9144, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
