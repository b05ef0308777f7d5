name: capabilities asked up front
tags: [act_instruction, act_help, act_smalltalk, act_finish]
world: office
turns:
  - "hi, what can you do?"
  - "ok go to the kitchen and take a photo"
  - "that's all"
replies:
  - {turn: 1, match: 'I can move, turn'}
  - {turn: 2, match: 'Added steps 1-2'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
