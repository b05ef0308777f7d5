name: what is the plan for a kitchen photo
tags: [act_readback]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "what's the plan?"
  - "that's all"
replies:
  - {turn: 3, match: '1\. Go to the kitchen\.'}
  - {turn: 3, match: '2\. Take a photo\.'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
