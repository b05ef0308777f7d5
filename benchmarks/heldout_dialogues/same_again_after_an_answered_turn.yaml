name: same again after an answered turn
tags: [act_instruction, act_repeat, act_answer, act_finish]
world: office
turns:
  - "turn"
  - "left"
  - "move forward 2 feet"
  - "same again"
  - "done now"
replies:
  - {turn: 1, match: 'Which way'}
  - {turn: 2, match: 'Step 1 is now: turn 90° left'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0.6096, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
