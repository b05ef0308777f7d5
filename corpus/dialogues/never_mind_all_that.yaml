name: never mind all that
tags: [act_restart]
world: office
turns:
  - "go to the office"
  - "say hi"
  - "turn left"
  - "never mind all that, let's start over"
  - "go to the office door"
  - "move forward 1 meter"
  - "say knock knock"
  - "we're done"
replies:
  - {turn: 4, match: 'Started (over|a new task)'}
  - {turn: 5, match: 'Added step 1: go to the office door\.'}
  - {turn: 6, match: 'Added step 2: move forward 1 m\.'}
  - {turn: 7, match: 'Added step 3: say "knock knock"\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office door") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Say("knock knock") then 4)
  ::V(4, end)
  ::nil)
tasks: []
