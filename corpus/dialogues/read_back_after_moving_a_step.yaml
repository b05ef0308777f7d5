name: read back after moving a step
tags: [act_readback]
world: office
turns:
  - "take a photo"
  - "go to the lab"
  - "say cheese"
  - "move step 3 before step 1"
  - "read it back"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 3 \(say "cheese"\) before step 1\.'}
  - {turn: 5, match: '1\. Say "cheese"\.'}
  - {turn: 5, match: '2\. Take a photo\.'}
  - {turn: 5, match: '3\. Go to the lab\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Say("cheese") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
tasks: []
