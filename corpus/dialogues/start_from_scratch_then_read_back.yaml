name: start from scratch then read back
tags: [act_restart, act_readback]
world: office
turns:
  - "go to the lab"
  - "wait 3 seconds"
  - "start from scratch"
  - "go to the kitchen"
  - "take a photo"
  - "read it back"
  - "that's everything"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 6, match: '1\. Go to the kitchen\.'}
  - {turn: 6, match: '2\. Take a photo\.'}
  - {turn: 6, match: '^(?![\s\S]*lab)'}
  - {turn: 6, match: '^(?![\s\S]*Wait 3)'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
