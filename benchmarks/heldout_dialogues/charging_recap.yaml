name: charging recap
tags: [act_instruction, act_readback, act_smalltalk, act_finish]
world: office
turns:
  - "go to the charging dock"
  - "wait 30 seconds"
  - "say fully charged"
  - "ok so what are the steps now?"
  - "nice, good robot"
  - "sounds good, that's all"
replies:
  - {turn: 4, match: '(?is)1\. go to the charging dock.*2\. wait 30 s'}
  - {turn: 5, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(30) then 3)
  ::V(3, do Say("fully charged") then 4)
  ::V(4, end)
  ::nil)
