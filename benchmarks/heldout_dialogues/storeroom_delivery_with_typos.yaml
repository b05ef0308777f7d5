name: storeroom delivery with typos
tags: [act_instruction, act_not_instruction, act_finish]
world: office
turns:
  - "go to teh storeroom"
  - "the storeroom is where we keep the old monitors"
  - "wiat 5 seconds"
  - "then go to the offce"
  - "say your package is here"
  - "thats all folks"
replies:
  - {turn: 1, match: 'Added step 1: go to the storeroom'}
  - {turn: 2, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 3, match: 'Added step 2: wait 5 s'}
  - {turn: 4, match: 'Added step 3: go to the office'}
  - {turn: 5, match: 'Added step 4'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, do Say("your package is here") then 5)
  ::V(5, end)
  ::nil)
