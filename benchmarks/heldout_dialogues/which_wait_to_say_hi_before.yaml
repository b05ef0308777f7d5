name: which wait to say hi before
tags: [act_instruction, act_ask, act_insert, act_finish]
world: office
turns:
  - "wait 2 seconds"
  - "go to the lab"
  - "wait 2 seconds"
  - "go to the kitchen"
  - "say hi before the wait"
  - "the second one"
  - "ok done"
replies:
  - {turn: 5, match: 'Do you mean step 1 \(wait 2 s\) or step 3 \(wait 2 s\)'}
  - {turn: 6, match: 'Inserted before step 3'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(2) then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Say("hi") then 4)
  ::V(4, do Wait(2) then 5)
  ::V(5, do Navigate("kitchen") then 6)
  ::V(6, end)
  ::nil)
