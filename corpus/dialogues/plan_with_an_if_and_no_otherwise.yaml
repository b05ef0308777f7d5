name: plan with an if and no otherwise
tags: [act_readback]
world: office
turns:
  - "go to the office"
  - "if you see the water bottle take a picture"
  - "nothing"
  - "go to the kitchen"
  - "what's the plan so far"
  - "that's all"
replies:
  - {turn: 3, match: 'I''ll just go on'}
  - {turn: 5, match: '1\. Go to the office\.'}
  - {turn: 5, match: '2\. If I see the water bottle:'}
  - {turn: 5, match: '3\. Take a photo\.'}
  - {turn: 5, match: '4\. Go to the kitchen\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, if Visible("water bottle") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, end)
  ::nil)
tasks: []
