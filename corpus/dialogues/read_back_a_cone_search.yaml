name: read back a cone search
tags: [act_readback]
world: office
turns:
  - "drive forward until you see the blue cone"
  - "turn right"
  - "say found it"
  - "can you read that back?"
  - "great, that's it"
replies:
  - {turn: 4, match: '1\. Move forward until I see the blue cone\.'}
  - {turn: 4, match: '2\. Turn 90° right\.'}
  - {turn: 4, match: '3\. Say "found it"\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("found it") then 4)
  ::V(4, end)
  ::nil)
tasks: []
