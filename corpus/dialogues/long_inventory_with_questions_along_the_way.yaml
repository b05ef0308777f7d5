name: long inventory with questions along the way
tags: [act_long, act_restart, act_finish, act_readback]
world: office
turns:
  - "go to the lab"
  - "say hi"
  - "let's start over"
  - "go to the kitchen"
  - "move forward"
  - "2 meters"
  - "turn right"
  - "move forward 1 meter"
  - "turn right"
  - "take a photo"
  - "go to the crate"
  - "say crate found"
  - "wait"
  - "4 seconds"
  - "turn"
  - "left"
  - "go to the water bottle"
  - "take a photo"
  - "go to the hard hats"
  - "take a photo"
  - "go to the shovel"
  - "take a photo"
  - "face east"
  - "move forward"
  - "that's it"
  - "3 feet"
  - "say inventory complete"
  - "what's the plan"
  - "that's it"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the kitchen\.'}
  - {turn: 5, match: 'How far'}
  - {turn: 6, match: 'Step 2 is now: move forward 2 m\.'}
  - {turn: 13, match: 'How long'}
  - {turn: 14, match: 'Step 9 is now: wait 4 s\.'}
  - {turn: 15, match: 'Which way'}
  - {turn: 16, match: 'Step 10 is now: turn 90° left\.'}
  - {turn: 24, match: 'How far'}
  - {turn: 25, match: '(?i)how far'}
  - {turn: 25, match: '^(?![\s\S]*Done: that is the whole task)'}
  - {turn: 26, match: 'Step 18 is now: move forward 0\.91 m'}
  - {turn: 28, match: '(?<!\d)2\. Move forward 2 m\.'}
  - {turn: 28, match: '(?<!\d)9\. Wait 4 s\.'}
  - {turn: 28, match: '(?<!\d)10\. Turn 90° left\.'}
  - {turn: 28, match: '(?<!\d)18\. Move forward 0\.91 m'}
  - {turn: 28, match: '^(?![\s\S]*"hi")'}
  - {turn: 29, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
  ::V(5, do Move(0, 0, -1.5708, 0.5, 0.5) then 6)
  ::V(6, do Photo() then 7)
  ::V(7, do Navigate("crate") then 8)
  ::V(8, do Say("crate found") then 9)
  ::V(9, do Wait(4) then 10)
  ::V(10, do Move(0, 0, 1.5708, 0.5, 0.5) then 11)
  ::V(11, do Navigate("water bottle") then 12)
  ::V(12, do Photo() then 13)
  ::V(13, do Navigate("hard hats") then 14)
  ::V(14, do Photo() then 15)
  ::V(15, do Navigate("shovel") then 16)
  ::V(16, do Photo() then 17)
  ::V(17, do Face(0) then 18)
  ::V(18, do Move(0.9144, 0, 0, 0.5, 0.5) then 19)
  ::V(19, do Say("inventory complete") then 20)
  ::V(20, end)
  ::nil)
tasks: []
