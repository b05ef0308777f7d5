name: read back after an insert
tags: [numbering_and_replies, act_insert, act_readback]
world: office
turns:
  - "go to the lab"
  - "say hi"
  - "insert a photo after step 1"
  - "read it back"
replies:
  - {turn: 3, match: 'Inserted after step 1: take a photo'}
  - {turn: 4, match: '(?<!\d)2\. Take a photo\.'}
  - {turn: 4, match: '(?<!\d)3\. Say "hi"\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("hi") then 4)
  ::V(4, end)
  ::nil)
