name: delete the wait after the door question
tags: [act_delete, if, asked, wait]
world: office
turns:
  - "if the door is open, go to the kitchen, otherwise say the door is closed"
  - "wait 3 seconds"
  - "say over"
  - "delete step 4"
  - "we're done"
replies:
  - {turn: 4, match: 'Deleted step 4 \(wait 3 s\)'}
program: |
  P(V(1, if Asked("is the door open?") then 2 else 3),
  V(2, do Navigate("kitchen") then 4)
  ::V(3, do Say("the door is closed") then 4)
  ::V(4, do Say("over") then 5)
  ::V(5, end)
  ::nil)
