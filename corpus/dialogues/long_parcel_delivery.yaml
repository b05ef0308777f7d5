name: long parcel delivery
tags: [act_long, act_readback, act_show]
world: office
turns:
  - "go to the storeroom"
  - "say picking up the parcel"
  - "wait 10 seconds"
  - "go to the hallway"
  - "go to the office door"
  - "say delivery"
  - "sorry, I meant say parcel delivery"
  - "wait 5 seconds"
  - "go to the office"
  - "turn left"
  - "move forward 1 meter"
  - "say here is your parcel"
  - "wait 15 seconds"
  - "turn around"
  - "go to the kitchen"
  - "sorry, I meant the lab"
  - "say picking up samples"
  - "take a photo"
  - "go to the lab door"
  - "face south"
  - "move forward 2 meters"
  - "read it back"
  - "go to the kitchen"
  - "say samples delivered"
  - "wait 5 seconds"
  - "go to the coffee machine"
  - "take a photo"
  - "delete step 24"
  - "say break time"
  - "go to the charging dock"
  - "face north"
  - "wait 30 seconds"
  - "show me the program"
  - "that's all"
replies:
  - {turn: 7, match: 'Changed step 6: say "delivery" → say "parcel delivery"\.'}
  - {turn: 16, match: 'Changed step 14: go to the kitchen → go to the lab\.'}
  - {turn: 22, match: '(?<!\d)6\. Say "parcel delivery"\.'}
  - {turn: 22, match: '(?<!\d)14\. Go to the lab\.'}
  - {turn: 22, match: '(?<!\d)19\. Move forward 2 m\.'}
  - {turn: 28, match: 'Deleted step 24 \(take a photo\)\.'}
  - {turn: 29, match: 'Added step 24: say "break time"\.'}
  - {turn: 33, match: 'P\(V\(1, do Navigate\("storeroom"\) then 2\)'}
  - {turn: 33, match: 'Say\("break time"\)'}
  - {turn: 34, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Say("picking up the parcel") then 3)
  ::V(3, do Wait(10) then 4)
  ::V(4, do Navigate("hallway") then 5)
  ::V(5, do Navigate("office door") then 6)
  ::V(6, do Say("parcel delivery") then 7)
  ::V(7, do Wait(5) then 8)
  ::V(8, do Navigate("office") then 9)
  ::V(9, do Move(0, 0, 1.5708, 0.5, 0.5) then 10)
  ::V(10, do Move(1, 0, 0, 0.5, 0.5) then 11)
  ::V(11, do Say("here is your parcel") then 12)
  ::V(12, do Wait(15) then 13)
  ::V(13, do Move(0, 0, 3.1416, 0.5, 0.5) then 14)
  ::V(14, do Navigate("lab") then 15)
  ::V(15, do Say("picking up samples") then 16)
  ::V(16, do Photo() then 17)
  ::V(17, do Navigate("lab door") then 18)
  ::V(18, do Face(-1.5708) then 19)
  ::V(19, do Move(2, 0, 0, 0.5, 0.5) then 20)
  ::V(20, do Navigate("kitchen") then 21)
  ::V(21, do Say("samples delivered") then 22)
  ::V(22, do Wait(5) then 23)
  ::V(23, do Navigate("coffee machine") then 24)
  ::V(24, do Say("break time") then 25)
  ::V(25, do Navigate("charging dock") then 26)
  ::V(26, do Face(1.5708) then 27)
  ::V(27, do Wait(30) then 28)
  ::V(28, end)
  ::nil)
tasks: []
