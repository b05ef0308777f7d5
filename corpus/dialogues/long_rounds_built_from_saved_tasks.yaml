name: long rounds built from saved tasks
tags: [act_long, act_save, act_use_task, act_query_task, act_readback]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "save this as breakfast check"
  - "go to the lab"
  - "drive forward until you see the crate"
  - "take a photo"
  - "turn around"
  - "save this as crate hunt"
  - "go to the office"
  - "say starting the rounds"
  - "breakfast check"
  - "wait 5 seconds"
  - "then crate hunt"
  - "go to the hallway"
  - "face north"
  - "no, face east"
  - "move forward 2 meters"
  - "turn left"
  - "move forward 2 meters"
  - "turn left"
  - "what's the plan?"
  - "go to the storeroom"
  - "say storeroom"
  - "undo that"
  - "take a photo"
  - "go to the charging dock"
  - "what is crate hunt?"
  - "say rounds complete"
  - "wait 3 seconds"
  - "breakfast check again"
  - "go to the office"
  - "say bye"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''breakfast check'''}
  - {turn: 8, match: 'Saved ''crate hunt'''}
  - {turn: 11, match: 'Using your task ''breakfast check'''}
  - {turn: 11, match: 'Added steps 3-4'}
  - {turn: 13, match: 'Using your task ''crate hunt'''}
  - {turn: 13, match: 'Added steps 6-9'}
  - {turn: 16, match: 'Changed step 11: face north → face east\.'}
  - {turn: 21, match: '(?<!\d)3\. Go to the kitchen\.'}
  - {turn: 21, match: '(?<!\d)7\. Move forward until I see the crate\.'}
  - {turn: 21, match: '(?<!\d)11\. Face east\.'}
  - {turn: 24, match: 'Undone: took out step 17 \(say "storeroom"\)\.'}
  - {turn: 27, match: '''crate hunt'' is:'}
  - {turn: 27, match: '(?<!\d)4\. Turn 180° left'}
  - {turn: 30, match: 'Using your task ''breakfast check'''}
  - {turn: 30, match: 'Added steps 21-22'}
  - {turn: 33, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("starting the rounds") then 3)
  ::V(3, do Navigate("kitchen") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, do Wait(5) then 6)
  ::V(6, do Navigate("lab") then 7)
  ::V(7, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 8)
  ::V(8, do Photo() then 9)
  ::V(9, do Move(0, 0, 3.1416, 0.5, 0.5) then 10)
  ::V(10, do Navigate("hallway") then 11)
  ::V(11, do Face(0) then 12)
  ::V(12, do Move(2, 0, 0, 0.5, 0.5) then 13)
  ::V(13, do Move(0, 0, 1.5708, 0.5, 0.5) then 14)
  ::V(14, do Move(2, 0, 0, 0.5, 0.5) then 15)
  ::V(15, do Move(0, 0, 1.5708, 0.5, 0.5) then 16)
  ::V(16, do Navigate("storeroom") then 17)
  ::V(17, do Photo() then 18)
  ::V(18, do Navigate("charging dock") then 19)
  ::V(19, do Say("rounds complete") then 20)
  ::V(20, do Wait(3) then 21)
  ::V(21, do Navigate("kitchen") then 22)
  ::V(22, do Photo() then 23)
  ::V(23, do Navigate("office") then 24)
  ::V(24, do Say("bye") then 25)
  ::V(25, end)
  ::nil)
tasks: [breakfast check, crate hunt]
