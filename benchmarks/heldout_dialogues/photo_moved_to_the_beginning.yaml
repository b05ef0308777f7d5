name: photo moved to the beginning
tags: [act_instruction, act_move, act_finish]
world: office
turns:
  - "go to the lab"
  - "turn left"
  - "take a photo"
  - "move step 3 to the beginning"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 3 \(take a photo\) before step 1'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
