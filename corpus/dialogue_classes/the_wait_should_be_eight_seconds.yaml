name: the wait should be eight seconds
tags: [numbering_and_replies, act_correct, wait]
world: office
turns:
  - "go to the kitchen"
  - "wait 3 seconds"
  - "say coffee"
  - "the wait should be 8 seconds"
  - "done"
replies:
  - {turn: 4, match: 'Changed step 2: wait 3 s → wait 8 s'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(8) then 3)
  ::V(3, do Say("coffee") then 4)
  ::V(4, end)
  ::nil)
