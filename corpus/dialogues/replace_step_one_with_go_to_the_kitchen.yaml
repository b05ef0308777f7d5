name: replace step one with go to the kitchen
tags: [act_replace, navigate]
world: office
turns:
  - "go to the lab"
  - "take a picture"
  - "turn right"
  - "replace step 1 with go to the kitchen"
  - "that's it for now"
replies:
  - {turn: 4, match: '(Replaced|Changed) step 1: go to the lab → go to the kitchen'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
