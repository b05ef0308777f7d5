name: long terse drill in feet and degrees
tags: [act_long, act_readback, act_show]
world: office
turns:
  - "face north"
  - "forward 5 feet"
  - "turn right 30 degrees"
  - "forward 10 feet"
  - "turn left 60 degrees"
  - "back up 2 feet"
  - "take a photo"
  - "move left 1 meter"
  - "move right 2 meters"
  - "no, 3 meters"
  - "turn right 120 degrees"
  - "wait 2 seconds"
  - "forward 1.5 meters"
  - "turn around"
  - "read it back"
  - "face west"
  - "drive until you hit the wall"
  - "back up 1 foot"
  - "take a photo"
  - "turn left 45 degrees"
  - "undo"
  - "turn right 45 degrees"
  - "forward 2 meters"
  - "face south"
  - "wait 3 seconds"
  - "show the code"
  - "done"
replies:
  - {turn: 3, match: 'Added step 3: turn 30° right\.'}
  - {turn: 10, match: 'Changed step 9: move right 2 m → move right 3 m\.'}
  - {turn: 15, match: '(?<!\d)2\. Move forward 1\.52 m'}
  - {turn: 15, match: '(?<!\d)4\. Move forward 3\.05 m'}
  - {turn: 15, match: '(?<!\d)9\. Move right 3 m\.'}
  - {turn: 15, match: '(?<!\d)10\. Turn 120° right\.'}
  - {turn: 15, match: '(?<!\d)12\. Move forward 1\.5 m\.'}
  - {turn: 21, match: 'Undone: took out step 18 \(turn 45° left\)\.'}
  - {turn: 22, match: 'Added step 18: turn 45° right\.'}
  - {turn: 26, match: 'Move\(1\.524, 0, 0, 0\.5, 0\.5\)'}
  - {turn: 26, match: 'Move\(0, 0, -2\.0944, 0\.5, 0\.5\)'}
  - {turn: 26, match: 'Move\(-0\.3048, 0, 0, 0\.5, 0\.5\)'}
  - {turn: 27, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(1.524, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -0.5236, 0.5, 0.5) then 4)
  ::V(4, do Move(3.048, 0, 0, 0.5, 0.5) then 5)
  ::V(5, do Move(0, 0, 1.0472, 0.5, 0.5) then 6)
  ::V(6, do Move(-0.6096, 0, 0, 0.5, 0.5) then 7)
  ::V(7, do Photo() then 8)
  ::V(8, do Move(0, 1, 0, 0.5, 0.5) then 9)
  ::V(9, do Move(0, -3, 0, 0.5, 0.5) then 10)
  ::V(10, do Move(0, 0, -2.0944, 0.5, 0.5) then 11)
  ::V(11, do Wait(2) then 12)
  ::V(12, do Move(1.5, 0, 0, 0.5, 0.5) then 13)
  ::V(13, do Move(0, 0, 3.1416, 0.5, 0.5) then 14)
  ::V(14, do Face(3.1416) then 15)
  ::V(15, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 16)
  ::V(16, do Move(-0.3048, 0, 0, 0.5, 0.5) then 17)
  ::V(17, do Photo() then 18)
  ::V(18, do Move(0, 0, -0.7854, 0.5, 0.5) then 19)
  ::V(19, do Move(2, 0, 0, 0.5, 0.5) then 20)
  ::V(20, do Face(-1.5708) then 21)
  ::V(21, do Wait(3) then 22)
  ::V(22, end)
  ::nil)
tasks: []
