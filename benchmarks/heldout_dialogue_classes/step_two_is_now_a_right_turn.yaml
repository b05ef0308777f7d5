name: step two is now a right turn
tags: [numbering_and_replies, act_answer, hole_direction]
world: office
turns:
  - "go to the office"
  - "turn"
  - "take a photo"
  - "right"
  - "done"
replies:
  - {turn: 2, match: 'Which way should I turn'}
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Step 2 is now: turn 90° right'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
