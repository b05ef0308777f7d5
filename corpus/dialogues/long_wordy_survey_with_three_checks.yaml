name: long wordy survey with three checks
tags: [act_long, act_readback]
world: office
turns:
  - "first I want you to go to the lab"
  - "then, if you see the crate, take a photo, otherwise say no crate"
  - "after that I'd like you to go to the storeroom"
  - "and if you see the shovel, say shovel here, otherwise say shovel missing"
  - "then head to the hallway"
  - "and wait 2 seconds"
  - "then I want you to turn left"
  - "and move forward 3 meters"
  - "hmm no, make it 4 meters"
  - "then take a picture"
  - "now go to the kitchen"
  - "and if you see the barista, say good morning, otherwise wait 10 seconds"
  - "can you read back everything so far?"
  - "then go to the coffee machine"
  - "and take a picture"
  - "then go to the office"
  - "and say the report is ready"
  - "then face north"
  - "and wait 5 seconds"
  - "actually, 6 seconds"
  - "then go to the office door"
  - "and turn around"
  - "then drive forward until you reach the kitchen door"
  - "and say knock knock"
  - "then go to the charging dock"
  - "and that's it, we're done here"
replies:
  - {turn: 9, match: 'Changed step 12: move forward 3 m → move forward 4 m\.'}
  - {turn: 13, match: '(?<!\d)2\. If I see the crate:'}
  - {turn: 13, match: '(?<!\d)3\. Take a photo\.'}
  - {turn: 13, match: '(?<!\d)4\. Say "no crate"\.'}
  - {turn: 13, match: '(?<!\d)6\. If I see the shovel:'}
  - {turn: 13, match: '(?<!\d)8\. Say "shovel missing"\.'}
  - {turn: 13, match: '(?<!\d)12\. Move forward 4 m\.'}
  - {turn: 13, match: '(?<!\d)15\. If I see the barista:'}
  - {turn: 13, match: '(?<!\d)17\. Wait 10 s\.'}
  - {turn: 20, match: 'Changed step 23: wait 5 s → wait 6 s\.'}
  - {turn: 23, match: 'Added step 26: move forward until I am within 0\.5 m of the kitchen door\.'}
  - {turn: 26, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, if Visible("crate") then 3 else 4)
  ::V(3, do Photo() then 5)
  ::V(4, do Say("no crate") then 5)
  ::V(5, do Navigate("storeroom") then 6)
  ::V(6, if Visible("shovel") then 7 else 8)
  ::V(7, do Say("shovel here") then 9)
  ::V(8, do Say("shovel missing") then 9)
  ::V(9, do Navigate("hallway") then 10)
  ::V(10, do Wait(2) then 11)
  ::V(11, do Move(0, 0, 1.5708, 0.5, 0.5) then 12)
  ::V(12, do Move(4, 0, 0, 0.5, 0.5) then 13)
  ::V(13, do Photo() then 14)
  ::V(14, do Navigate("kitchen") then 15)
  ::V(15, if Visible("barista") then 16 else 17)
  ::V(16, do Say("good morning") then 18)
  ::V(17, do Wait(10) then 18)
  ::V(18, do Navigate("coffee machine") then 19)
  ::V(19, do Photo() then 20)
  ::V(20, do Navigate("office") then 21)
  ::V(21, do Say("the report is ready") then 22)
  ::V(22, do Face(1.5708) then 23)
  ::V(23, do Wait(6) then 24)
  ::V(24, do Navigate("office door") then 25)
  ::V(25, do Move(0, 0, 3.1416, 0.5, 0.5) then 26)
  ::V(26, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen door") then 27)
  ::V(27, do Say("knock knock") then 28)
  ::V(28, do Navigate("charging dock") then 29)
  ::V(29, end)
  ::nil)
tasks: []
