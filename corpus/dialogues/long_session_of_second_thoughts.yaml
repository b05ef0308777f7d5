name: long session of second thoughts
tags: [act_long, act_readback]
world: office
turns:
  - "go to the red cone"
  - "no, sorry, the blue cone"
  - "take a photo"
  - "turn left"
  - "sorry, right"
  - "move forward 2 meters"
  - "go to the kitchen"
  - "say hi"
  - "actually, say hi there"
  - "wait 3 seconds"
  - "go to the lab"
  - "take a photo"
  - "take a photo after step 5"
  - "go to the office"
  - "face east"
  - "replace step 12 with face west"
  - "say report"
  - "go to the hallway"
  - "move step 14 before step 11"
  - "read back the steps"
  - "go to the storeroom"
  - "drive forward until you see the crate"
  - "take a photo"
  - "undo"
  - "say found the crate"
  - "delete step 4"
  - "go to the charging dock"
  - "what's the plan"
  - "that's everything"
replies:
  - {turn: 2, match: 'Changed step 1: go to the red cone → go to the blue cone\.'}
  - {turn: 5, match: 'Changed step 3: turn 90° left → turn 90° right\.'}
  - {turn: 9, match: 'Changed step 6: say "hi" → say "hi there"\.'}
  - {turn: 13, match: 'Inserted after step 5: take a photo\.'}
  - {turn: 16, match: 'Replaced step 12: face east → face west\.'}
  - {turn: 19, match: 'Moved step 14 \(go to the hallway\) before step 11\.'}
  - {turn: 20, match: '(?<!\d)6\. Take a photo\.'}
  - {turn: 20, match: '(?<!\d)11\. Go to the hallway\.'}
  - {turn: 20, match: '(?<!\d)12\. Go to the office\.'}
  - {turn: 20, match: '(?<!\d)13\. Face west\.'}
  - {turn: 24, match: 'Undone: took out step 17 \(take a photo\)\.'}
  - {turn: 26, match: 'Deleted step 4 \(move forward 2 m\)\.'}
  - {turn: 28, match: '(?<!\d)4\. Go to the kitchen\.'}
  - {turn: 28, match: '(?<!\d)16\. Say "found the crate"\.'}
  - {turn: 28, match: '(?<!\d)17\. Go to the charging dock\.'}
  - {turn: 29, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, do Photo() then 6)
  ::V(6, do Say("hi there") then 7)
  ::V(7, do Wait(3) then 8)
  ::V(8, do Navigate("lab") then 9)
  ::V(9, do Photo() then 10)
  ::V(10, do Navigate("hallway") then 11)
  ::V(11, do Navigate("office") then 12)
  ::V(12, do Face(3.1416) then 13)
  ::V(13, do Say("report") then 14)
  ::V(14, do Navigate("storeroom") then 15)
  ::V(15, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 16)
  ::V(16, do Say("found the crate") then 17)
  ::V(17, do Navigate("charging dock") then 18)
  ::V(18, end)
  ::nil)
tasks: []
