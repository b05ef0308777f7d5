name: saved task steps are numbered
tags: [numbering_and_replies, act_use_task, act_delete]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "save this as snap"
  - "go to the office"
  - "snap"
  - "delete step 3"
  - "done"
replies:
  - {turn: 5, match: 'Added steps 2-3'}
  - {turn: 6, match: 'Deleted step 3 \(take a photo\)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, end)
  ::nil)
tasks: [snap]
