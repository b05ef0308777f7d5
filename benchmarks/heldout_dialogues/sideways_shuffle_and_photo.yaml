name: sideways shuffle and photo
tags: [act_instruction, act_finish]
world: office
turns:
  - "move left 1 meter"
  - "then move right 2 feet"
  - "take a photo"
  - "thats all"
replies:
  - {turn: 1, match: 'Added step 1: move left 1 m'}
  - {turn: 2, match: 'Added step 2: move right 0\.61 m'}
  - {turn: 3, match: 'Added step 3'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 1, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, -0.6096, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
