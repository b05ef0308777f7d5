name: long morning round with corrections
tags: [act_long, act_readback]
world: office
turns:
  - "go to the kitchen"
  - "say good morning"
  - "turn left"
  - "move forward 2 meters"
  - "no, 3 meters"
  - "take a photo"
  - "go to the lab"
  - "wait 5 seconds"
  - "say anyone here"
  - "turn right"
  - "drive forward until you see the crate"
  - "take a picture"
  - "what's the plan so far?"
  - "go to the hallway"
  - "face north"
  - "sorry, face south"
  - "wait 2 seconds"
  - "go to the storeroom"
  - "take a photo"
  - "undo that"
  - "say storeroom checked"
  - "go to the charging dock"
  - "turn around"
  - "back up 1 meter"
  - "say charging now"
  - "wait 10 seconds"
  - "read it back"
  - "that's everything"
replies:
  - {turn: 5, match: 'Changed step 4: move forward 2 m → move forward 3 m\.'}
  - {turn: 12, match: 'Added step 11: take a photo\.'}
  - {turn: 13, match: '(?<!\d)4\. Move forward 3 m\.'}
  - {turn: 13, match: '(?<!\d)10\. Move forward until I see the crate\.'}
  - {turn: 13, match: '(?<!\d)11\. Take a photo\.'}
  - {turn: 16, match: 'Changed step 13: face north → face south\.'}
  - {turn: 20, match: 'Undone: took out step 16 \(take a photo\)\.'}
  - {turn: 21, match: 'Added step 16: say "storeroom checked"\.'}
  - {turn: 27, match: '(?<!\d)13\. Face south\.'}
  - {turn: 27, match: '(?<!\d)16\. Say "storeroom checked"\.'}
  - {turn: 27, match: '(?<!\d)21\. Wait 10 s\.'}
  - {turn: 28, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(3, 0, 0, 0.5, 0.5) then 5)
  ::V(5, do Photo() then 6)
  ::V(6, do Navigate("lab") then 7)
  ::V(7, do Wait(5) then 8)
  ::V(8, do Say("anyone here") then 9)
  ::V(9, do Move(0, 0, -1.5708, 0.5, 0.5) then 10)
  ::V(10, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 11)
  ::V(11, do Photo() then 12)
  ::V(12, do Navigate("hallway") then 13)
  ::V(13, do Face(-1.5708) then 14)
  ::V(14, do Wait(2) then 15)
  ::V(15, do Navigate("storeroom") then 16)
  ::V(16, do Say("storeroom checked") then 17)
  ::V(17, do Navigate("charging dock") then 18)
  ::V(18, do Move(0, 0, 3.1416, 0.5, 0.5) then 19)
  ::V(19, do Move(-1, 0, 0, 0.5, 0.5) then 20)
  ::V(20, do Say("charging now") then 21)
  ::V(21, do Wait(10) then 22)
  ::V(22, end)
  ::nil)
tasks: []
