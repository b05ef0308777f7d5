name: which photo to delete
tags: [act_instruction, act_ask, act_delete, act_finish]
world: office
turns:
  - "take a photo"
  - "turn left"
  - "take a photo"
  - "delete the photo"
  - "the first one"
  - "done"
replies:
  - {turn: 4, match: 'Do you mean step 1 \(take a photo\) or step 3 \(take a photo\)'}
  - {turn: 5, match: 'Deleted step 1'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
