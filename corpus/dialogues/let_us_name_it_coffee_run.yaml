name: let us name it coffee run
tags: [act_save]
world: office
turns:
  - "go to the coffee machine"
  - "say one coffee"
  - "go to the office"
  - "let's name it coffee run"
  - "turn around"
  - "done"
replies:
  - {turn: 4, match: 'Saved ''coffee run'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 5, match: 'Added step 1: turn 180° left'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
tasks: [coffee run]
