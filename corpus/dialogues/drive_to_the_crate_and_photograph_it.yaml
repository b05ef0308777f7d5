# "a photo of it" is a photo of the crate: the robot turns to face it first (LookAt, issue 10)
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
  - {turn: 2, match: 'Added steps 2-3: turn to face the crate; take a photo'}
  - {turn: 3, match: 'Added step 4: turn 180° left \(turn around\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, do LookAt("crate") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
