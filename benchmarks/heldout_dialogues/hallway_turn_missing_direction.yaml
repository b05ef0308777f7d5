name: hallway turn missing direction
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "go to the hallway"
  - "turn 45 degrees"
  - "right"
  - "take a photo"
  - "that's the whole thing"
replies:
  - {turn: 2, match: 'Which way'}
  - {turn: 3, match: 'Step 2 is now: turn 45° right'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
