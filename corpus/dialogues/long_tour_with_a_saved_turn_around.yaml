name: long tour with a saved turn around
tags: [act_long, act_save, act_use_task, act_query_task, act_readback]
world: office
turns:
  - "turn left"
  - "turn left"
  - "save this as turn around"
  - "go to the kitchen"
  - "turn around"
  - "take a photo"
  - "go to the lab"
  - "turn around"
  - "take a photo"
  - "go to the office"
  - "turn around"
  - "take a photo"
  - "what is turn around?"
  - "save this as three rooms"
  - "go to the charging dock"
  - "wait 5 seconds"
  - "three rooms"
  - "go to the hallway"
  - "say halfway"
  - "no, say halfway there"
  - "go to the storeroom"
  - "turn around"
  - "take a picture"
  - "go to the red cone"
  - "go to the blue cone"
  - "go to the charging dock"
  - "what's the plan"
  - "that's all for now"
replies:
  - {turn: 3, match: 'Saved ''turn around'''}
  - {turn: 5, match: 'Using your task ''turn around'''}
  - {turn: 5, match: 'Added steps 2-3'}
  - {turn: 8, match: 'Using your task ''turn around'''}
  - {turn: 11, match: 'Using your task ''turn around'''}
  - {turn: 13, match: '''turn around'' is:'}
  - {turn: 13, match: '(?<!\d)1\. Turn 90° left\.'}
  - {turn: 13, match: '(?<!\d)2\. Turn 90° left\.'}
  - {turn: 14, match: 'Saved ''three rooms'''}
  - {turn: 14, match: 'started a new task'}
  - {turn: 17, match: 'Using your task ''three rooms'''}
  - {turn: 17, match: 'Added steps 3-14'}
  - {turn: 20, match: 'Changed step 16: say "halfway" → say "halfway there"\.'}
  - {turn: 22, match: 'Using your task ''turn around'''}
  - {turn: 27, match: '(?<!\d)3\. Go to the kitchen\.'}
  - {turn: 27, match: '(?<!\d)16\. Say "halfway there"\.'}
  - {turn: 27, match: '(?<!\d)23\. Go to the charging dock\.'}
  - {turn: 28, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Navigate("kitchen") then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, do Move(0, 0, 1.5708, 0.5, 0.5) then 6)
  ::V(6, do Photo() then 7)
  ::V(7, do Navigate("lab") then 8)
  ::V(8, do Move(0, 0, 1.5708, 0.5, 0.5) then 9)
  ::V(9, do Move(0, 0, 1.5708, 0.5, 0.5) then 10)
  ::V(10, do Photo() then 11)
  ::V(11, do Navigate("office") then 12)
  ::V(12, do Move(0, 0, 1.5708, 0.5, 0.5) then 13)
  ::V(13, do Move(0, 0, 1.5708, 0.5, 0.5) then 14)
  ::V(14, do Photo() then 15)
  ::V(15, do Navigate("hallway") then 16)
  ::V(16, do Say("halfway there") then 17)
  ::V(17, do Navigate("storeroom") then 18)
  ::V(18, do Move(0, 0, 1.5708, 0.5, 0.5) then 19)
  ::V(19, do Move(0, 0, 1.5708, 0.5, 0.5) then 20)
  ::V(20, do Photo() then 21)
  ::V(21, do Navigate("red cone") then 22)
  ::V(22, do Navigate("blue cone") then 23)
  ::V(23, do Navigate("charging dock") then 24)
  ::V(24, end)
  ::nil)
tasks: [turn around, three rooms]
