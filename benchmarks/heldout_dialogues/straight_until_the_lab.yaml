name: straight until the lab
tags: [act_instruction, act_smalltalk, act_finish]
world: office
turns:
  - "good morning!"
  - "go straight until you reach the lab"
  - "say anyone here"
  - "wait 4 secs"
  - "ok that's the task"
replies:
  - {turn: 1, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 2, match: 'move forward until I am within 0\.5 m of the lab'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Added step 3: wait 4 s'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "lab") then 2),
  V(2, do Say("anyone here") then 3)
  ::V(3, do Wait(4) then 4)
  ::V(4, end)
  ::nil)
