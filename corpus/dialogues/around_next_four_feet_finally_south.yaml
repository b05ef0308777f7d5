name: around next four feet finally south
tags: [do, turn, move, face, feet_degrees]
world: office
turns:
  - "Turn around. Next, drive forward four feet. Finally, face south."
  - "done"
replies:
  - {turn: 1, match: 'So far: Turn 180° left; Move 1\.22 m; Face south\.'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Move(1.2192, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Face(-1.5708) then 4)
  ::V(4, end)
  ::nil)
