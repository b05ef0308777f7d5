name: read back after an insert
tags: [act_readback]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "wait 3 seconds before step 2"
  - "read the steps back please"
  - "that's it"
replies:
  - {turn: 3, match: 'Inserted before step 2: wait 3 s\.'}
  - {turn: 4, match: '1\. Go to the kitchen\.'}
  - {turn: 4, match: '2\. Wait 3 s\.'}
  - {turn: 4, match: '3\. Take a photo\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: []
