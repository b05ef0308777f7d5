name: read back an if with an otherwise
tags: [act_readback]
world: office
turns:
  - "go to the lab"
  - "if you see the crate, take a photo, otherwise turn left"
  - "say all clear"
  - "read it back to me"
  - "that's everything"
replies:
  - {turn: 4, match: '1\. Go to the lab\.'}
  - {turn: 4, match: '2\. If I see the crate:'}
  - {turn: 4, match: '3\. Take a photo\.'}
  - {turn: 4, match: 'Otherwise:'}
  - {turn: 4, match: '4\. Turn 90° left\.'}
  - {turn: 4, match: '5\. Say "all clear"\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, if Visible("crate") then 3 else 4)
  ::V(3, do Photo() then 5)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, do Say("all clear") then 6)
  ::V(6, end)
  ::nil)
tasks: []
