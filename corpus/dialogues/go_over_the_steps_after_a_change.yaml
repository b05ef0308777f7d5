name: go over the steps after a change
tags: [act_readback]
world: office
turns:
  - "go to the storeroom"
  - "wait 2 seconds"
  - "no, 4 seconds"
  - "take a photo"
  - "go over the steps"
  - "that's all"
replies:
  - {turn: 3, match: 'Changed step 2: wait 2 s → wait 4 s\.'}
  - {turn: 5, match: '1\. Go to the storeroom\.'}
  - {turn: 5, match: '2\. Wait 4 s\.'}
  - {turn: 5, match: '3\. Take a photo\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Wait(4) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
