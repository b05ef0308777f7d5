name: patrol twice with a wait between
tags: [act_use_task, act_save]
world: office
turns:
  - "go to the hallway"
  - "go to the office"
  - "save this as patrol"
  - "patrol"
  - "wait 10 seconds"
  - "patrol again"
  - "that's it"
replies:
  - {turn: 3, match: 'Saved ''patrol'''}
  - {turn: 4, match: 'Using your task ''patrol'''}
  - {turn: 4, match: 'Added steps 1-2'}
  - {turn: 5, match: 'Added step 3: wait 10 s\.'}
  - {turn: 6, match: 'Using your task ''patrol'''}
  - {turn: 6, match: 'Added steps 4-5'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Wait(10) then 4)
  ::V(4, do Navigate("hallway") then 5)
  ::V(5, do Navigate("office") then 6)
  ::V(6, end)
  ::nil)
tasks: [patrol]
