name: like three feet
tags: [noise, move, turn, feet_degrees]
world: office
turns:
  - "yeah so go forward like three feet and then um turn left"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: move forward 0\.91 m; turn 90° left\.'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
