name: tell me the plan with a barista check
tags: [act_readback]
world: office
turns:
  - "go forward until you reach the kitchen"
  - "if you see the barista, say hello, otherwise take a photo"
  - "tell me the plan"
  - "that's all for now"
replies:
  - {turn: 3, match: '1\. Move forward until I am within 0\.5 m of the kitchen\.'}
  - {turn: 3, match: '2\. If I see the barista:'}
  - {turn: 3, match: '3\. Say "hello"\.'}
  - {turn: 3, match: 'Otherwise:'}
  - {turn: 3, match: '4\. Take a photo\.'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hello") then 5)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: []
