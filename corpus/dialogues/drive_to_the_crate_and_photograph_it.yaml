name: drive to the crate and photograph it
tags: [act_instruction, loop, photo, turn]
world: office
turns:
  - "drive forward until you see the crate"
  - "then take a photo of it"
  - "and turn around"
  - "finished"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I see the crate'}
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Added step 3: turn 180° left \(turn around\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
