name: no that is it
tags: [act_finish]
world: office
turns:
  - "drive forward until you reach the kitchen"
  - "say hello"
  - "no, that's it"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 0\.5 m of the kitchen\.'}
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 3, match: '^(?![\s\S]*Changed)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
tasks: []
