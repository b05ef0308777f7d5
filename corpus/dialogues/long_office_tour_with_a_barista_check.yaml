name: long office tour with a barista check
tags: [act_long, act_readback]
world: office
turns:
  - "go to the office"
  - "say good morning"
  - "take a photo"
  - "go to the kitchen"
  - "if you see the barista, say hello, otherwise wait 5 seconds"
  - "go to the coffee machine"
  - "take a picture"
  - "turn left"
  - "actually turn right"
  - "move forward 2 meters"
  - "go to the lab"
  - "drive forward until you see the shovel"
  - "take a photo"
  - "what have we got"
  - "go to the storeroom"
  - "wait 3 seconds"
  - "say anyone there"
  - "delete step 16"
  - "go to the hallway"
  - "face west"
  - "move forward 1 meter"
  - "no, 1.5 meters"
  - "take a photo"
  - "go to the charging dock"
  - "say tour complete"
  - "go over the steps"
  - "that's everything"
replies:
  - {turn: 9, match: 'Changed step 10: turn 90° left → turn 90° right\.'}
  - {turn: 14, match: '(?<!\d)5\. If I see the barista:'}
  - {turn: 14, match: '(?<!\d)6\. Say "hello"\.'}
  - {turn: 14, match: 'Otherwise:'}
  - {turn: 14, match: '(?<!\d)7\. Wait 5 s\.'}
  - {turn: 14, match: '(?<!\d)10\. Turn 90° right\.'}
  - {turn: 18, match: 'Deleted step 16 \(wait 3 s\)\.'}
  - {turn: 22, match: 'Changed step 19: move forward 1 m → move forward 1\.5 m\.'}
  - {turn: 26, match: '(?<!\d)16\. Say "anyone there"\.'}
  - {turn: 26, match: '(?<!\d)19\. Move forward 1\.5 m\.'}
  - {turn: 26, match: '(?<!\d)22\. Say "tour complete"\.'}
  - {turn: 27, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, if Visible("barista") then 6 else 7)
  ::V(6, do Say("hello") then 8)
  ::V(7, do Wait(5) then 8)
  ::V(8, do Navigate("coffee machine") then 9)
  ::V(9, do Photo() then 10)
  ::V(10, do Move(0, 0, -1.5708, 0.5, 0.5) then 11)
  ::V(11, do Move(2, 0, 0, 0.5, 0.5) then 12)
  ::V(12, do Navigate("lab") then 13)
  ::V(13, do Move(1, 0, 0, 0.5, 0.5) until Visible("shovel") then 14)
  ::V(14, do Photo() then 15)
  ::V(15, do Navigate("storeroom") then 16)
  ::V(16, do Say("anyone there") then 17)
  ::V(17, do Navigate("hallway") then 18)
  ::V(18, do Face(3.1416) then 19)
  ::V(19, do Move(1.5, 0, 0, 0.5, 0.5) then 20)
  ::V(20, do Photo() then 21)
  ::V(21, do Navigate("charging dock") then 22)
  ::V(22, do Say("tour complete") then 23)
  ::V(23, end)
  ::nil)
tasks: []
