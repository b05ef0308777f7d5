name: restart then fix the room
tags: [act_instruction, act_restart, act_correct, act_finish]
world: office
turns:
  - "go to the office"
  - "start again"
  - "go to the hallway"
  - "no, the storeroom"
  - "take a photo"
  - "that's all"
replies:
  - {turn: 2, match: 'Started over'}
  - {turn: 3, match: 'Added step 1'}
  - {turn: 4, match: 'Changed step 1'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
