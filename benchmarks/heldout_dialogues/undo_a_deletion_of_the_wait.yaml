name: undo a deletion of the wait
tags: [act_instruction, act_undo, act_delete, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "wait 2 seconds"
  - "say coffee time"
  - "delete step 2"
  - "undo that please"
  - "that's all"
replies:
  - {turn: 4, match: 'Deleted step 2'}
  - {turn: 5, match: 'Undone'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Say("coffee time") then 4)
  ::V(4, end)
  ::nil)
