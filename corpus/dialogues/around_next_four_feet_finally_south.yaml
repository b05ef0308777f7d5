name: around next four feet finally south
tags: [do, turn, move, face, feet_degrees]
world: office
turns:
  - "Turn around. Next, drive forward four feet. Finally, face south."
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-3: turn 180° left \(turn around\); move forward 1\.22 m; face south\.'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Move(1.2192, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Face(-1.5708) then 4)
  ::V(4, end)
  ::nil)
