# "a foot from the wall" is the distance of the obstacle the move stops at, not a one-foot move.
name: face east and drive till a foot from the wall
tags: [reading, do_until, obstacle, feet, american]
world: office
turns:
  - "face east"
  - "drive forward till you're a foot from the wall"
  - "then say made it"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: move forward until something is within 0\.3'}
  - {turn: 3, match: 'Added step 3: say "made it"'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.3048) then 3)
  ::V(3, do Say("made it") then 4)
  ::V(4, end)
  ::nil)
