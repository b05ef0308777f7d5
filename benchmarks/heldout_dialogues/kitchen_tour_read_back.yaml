name: kitchen tour read back
tags: [act_instruction, act_readback, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "turn left"
  - "take a photo"
  - "can you read that back to me?"
  - "great, that's it"
replies:
  - {turn: 4, match: '(?is)1\. go to the kitchen.*3\. take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
