name: hello pause twice over
tags: [reuse, act_use_task, twice, british]
world: office
turns:
  - "say hello"
  - "wait 2 seconds"
  - "save this as hello pause"
  - "go to the lab"
  - "do hello pause twice over"
  - "done"
replies:
  - {turn: 5, match: 'Using your task ''hello pause'''}
  - {turn: 5, match: 'Added steps 2-5'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, do Say("hello") then 5)
  ::V(5, do Wait(2) then 6)
  ::V(6, end)
  ::nil)
tasks: [hello pause]
