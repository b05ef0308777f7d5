name: read back after a delete
tags: [numbering_and_replies, act_readback, act_delete]
world: office
turns:
  - "go to the kitchen"
  - "turn right"
  - "wait 3 seconds"
  - "take a photo"
  - "delete step 2"
  - "what's the plan?"
replies:
  - {turn: 5, match: 'Deleted step 2 \(turn 90° right\)'}
  - {turn: 6, match: '(?<!\d)2\. Wait 3 s\.'}
  - {turn: 6, match: '(?<!\d)3\. Take a photo\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
