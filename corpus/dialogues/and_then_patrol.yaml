name: and then patrol
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the hallway"
  - "turn around"
  - "go to the lab"
  - "call this task patrol"
  - "face north"
  - "and then patrol"
  - "say patrol complete"
  - "that'll be all, cheers"
replies:
  - {turn: 4, match: 'Saved ''patrol'''}
  - {turn: 6, match: 'Using your task ''patrol'''}
  - {turn: 6, match: 'Added steps 2-4'}
  - {turn: 7, match: 'Added step 5: say "patrol complete"\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, do Navigate("lab") then 5)
  ::V(5, do Say("patrol complete") then 6)
  ::V(6, end)
  ::nil)
tasks: [patrol]
