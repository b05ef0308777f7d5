name: long terse security round
tags: [act_long, act_readback, act_show]
world: office
turns:
  - "go to the lab door"
  - "take a photo"
  - "go to the office door"
  - "take a photo"
  - "go to the kitchen door"
  - "take a photo"
  - "go to the door"
  - "wait 2 s"
  - "undo"
  - "wait 5 s"
  - "take a photo"
  - "turn around"
  - "forward 2 m"
  - "turn left"
  - "forward 3 m"
  - "turn left"
  - "say all secure"
  - "wait 1 s before step 2"
  - "go to the charging dock"
  - "face south"
  - "read it back"
  - "wait 60 s"
  - "say going to sleep"
  - "take a photo"
  - "delete step 21"
  - "face north"
  - "show the program"
  - "done"
replies:
  - {turn: 9, match: 'Undone: took out step 8 \(wait 2 s\)\.'}
  - {turn: 10, match: 'Added step 8: wait 5 s\.'}
  - {turn: 18, match: 'Inserted before step 2: wait 1 s\.'}
  - {turn: 21, match: '(?<!\d)2\. Wait 1 s\.'}
  - {turn: 21, match: '(?<!\d)9\. Wait 5 s\.'}
  - {turn: 21, match: '(?<!\d)16\. Say "all secure"\.'}
  - {turn: 21, match: '(?<!\d)18\. Face south\.'}
  - {turn: 25, match: 'Deleted step 21 \(take a photo\)\.'}
  - {turn: 26, match: 'Added step 21: face north\.'}
  - {turn: 27, match: 'P\(V\(1, do Navigate\("lab door"\) then 2\)'}
  - {turn: 27, match: 'Wait\(60\)'}
  - {turn: 28, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab door") then 2),
  V(2, do Wait(1) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("office door") then 5)
  ::V(5, do Photo() then 6)
  ::V(6, do Navigate("kitchen door") then 7)
  ::V(7, do Photo() then 8)
  ::V(8, do Navigate("door") then 9)
  ::V(9, do Wait(5) then 10)
  ::V(10, do Photo() then 11)
  ::V(11, do Move(0, 0, 3.1416, 0.5, 0.5) then 12)
  ::V(12, do Move(2, 0, 0, 0.5, 0.5) then 13)
  ::V(13, do Move(0, 0, 1.5708, 0.5, 0.5) then 14)
  ::V(14, do Move(3, 0, 0, 0.5, 0.5) then 15)
  ::V(15, do Move(0, 0, 1.5708, 0.5, 0.5) then 16)
  ::V(16, do Say("all secure") then 17)
  ::V(17, do Navigate("charging dock") then 18)
  ::V(18, do Face(-1.5708) then 19)
  ::V(19, do Wait(60) then 20)
  ::V(20, do Say("going to sleep") then 21)
  ::V(21, do Face(1.5708) then 22)
  ::V(22, end)
  ::nil)
tasks: []
