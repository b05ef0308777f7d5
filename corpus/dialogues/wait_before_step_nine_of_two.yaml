name: wait before step nine of two
tags: [act_ask, act_insert, past_end, wait]
world: office
turns:
  - "go to the hallway"
  - "say hi"
  - "put a 3 second wait before step 9"
  - "put a 3 second wait before step 2"
  - "done"
replies:
  - {turn: 3, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:no step 9|there is no|there.?s no|only (have |has )?2 steps|there are only|does not exist|doesn.?t exist|can.?t find|cannot find|not a step|only goes up to)'}
  - {turn: 4, match: 'Inserted before step 2: wait 3 s'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Say("hi") then 4)
  ::V(4, end)
  ::nil)
