name: lab door not office door
tags: [act_correct, navigate, wait]
world: office
turns:
  - "go to the office door"
  - "the lab door, not the office door"
  - "wait 2 seconds"
  - "and that's the task"
replies:
  - {turn: 2, match: 'Changed step 1: go to the office door → go to the lab door'}
  - {turn: 3, match: 'Added step 2: wait 2 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab door") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, end)
  ::nil)
