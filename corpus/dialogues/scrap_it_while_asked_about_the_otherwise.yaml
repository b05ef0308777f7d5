name: scrap it while asked about the otherwise
tags: [act_restart]
world: office
turns:
  - "go to the lab"
  - "if you see the shovel take a photo"
  - "scrap the whole thing and start fresh"
  - "go to the storeroom"
  - "drive until you hit the wall"
  - "nothing more"
replies:
  - {turn: 2, match: '(?i)if I don''t see the shovel'}
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the storeroom\.'}
  - {turn: 5, match: 'Added step 2: move forward until something is within 0\.5 m\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
