name: call this task patrol
tags: [act_save]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "go to the lab"
  - "call this task patrol"
  - "go to the kitchen"
  - "say lunch"
  - "that's all"
replies:
  - {turn: 4, match: 'Saved ''patrol'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 5, match: 'Added step 1: go to the kitchen\.'}
  - {turn: 6, match: 'Added step 2: say "lunch"\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("lunch") then 3)
  ::V(3, end)
  ::nil)
tasks: [patrol]
