name: um do the round twice then wait
tags: [reuse, act_use_task, twice, fillers]
world: office
turns:
  - "go to the kitchen"
  - "go to the storeroom"
  - "save this as round"
  - "um, do the round twice"
  - "then wait 5 seconds"
  - "done"
replies:
  - {turn: 4, match: 'Using your task ''round'''}
  - {turn: 4, match: 'Added steps 1-4'}
  - {turn: 5, match: 'Added step 5: wait 5 s'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("storeroom") then 3)
  ::V(3, do Navigate("kitchen") then 4)
  ::V(4, do Navigate("storeroom") then 5)
  ::V(5, do Wait(5) then 6)
  ::V(6, end)
  ::nil)
tasks: [round]
