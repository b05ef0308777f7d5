name: forward feet corrected
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "go forward 2 feet"
  - "no sorry, 4 feet"
  - "then take a picture"
  - "that's it"
replies:
  - {turn: 2, match: 'Changed step 1'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
