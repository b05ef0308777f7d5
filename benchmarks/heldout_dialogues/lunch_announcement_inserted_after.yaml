name: lunch announcement inserted after
tags: [act_instruction, act_insert, act_smalltalk, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "go to the office"
  - "after step 1 say lunch is here"
  - "thanks robot"
  - "ok thats the whole thing"
replies:
  - {turn: 3, match: 'Inserted after step 1'}
  - {turn: 4, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("lunch is here") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
