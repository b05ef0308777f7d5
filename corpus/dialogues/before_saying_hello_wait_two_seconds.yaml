name: before saying hello wait two seconds
tags: [act_insert, if, wait]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista say hello otherwise say nobody is here"
  - "then go to the office"
  - "before saying hello, wait 2 seconds"
  - "that's the task"
replies:
  - {turn: 4, match: 'Inserted before step 3: wait 2 s'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 5)
  ::V(3, do Wait(2) then 4)
  ::V(4, do Say("hello") then 6)
  ::V(5, do Say("nobody is here") then 6)
  ::V(6, do Navigate("office") then 7)
  ::V(7, end)
  ::nil)
