name: go over the plan facing north
tags: [act_readback]
world: office
turns:
  - "face north"
  - "move left 1 meter"
  - "take a photo"
  - "go over the plan"
  - "done"
replies:
  - {turn: 4, match: '1\. Face north\.'}
  - {turn: 4, match: '2\. Move left 1 m\.'}
  - {turn: 4, match: '3\. Take a photo\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Move(0, 1, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
