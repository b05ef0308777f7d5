name: greeting inserted at the very start
tags: [act_instruction, act_insert, act_finish]
world: office
turns:
  - "move forward 2 meters"
  - "take a photo"
  - "oh, at the very beginning, say starting now"
  - "that'll do"
replies:
  - {turn: 3, match: 'Inserted before step 1'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Say("starting now") then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
