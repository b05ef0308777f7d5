name: could you please add a wait before step two
tags: [act_insert, wait, polite]
world: office
turns:
  - "Please go to the hallway."
  - "Please say hello everyone."
  - "Please go to the kitchen."
  - "Could you please add a 5 second wait before step 2?"
  - "Thank you, that's everything."
replies:
  - {turn: 4, match: 'Inserted before step 2: wait 5 s'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Say("hello everyone") then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, end)
  ::nil)
