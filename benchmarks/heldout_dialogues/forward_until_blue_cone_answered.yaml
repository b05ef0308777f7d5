name: forward until blue cone answered
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "move forward"
  - "until you see the blue cone"
  - "then face south"
  - "say blue cone spotted"
  - "ok that's all"
replies:
  - {turn: 1, match: 'How far'}
  - {turn: 2, match: 'Step 1 is now: move forward until I see the blue cone'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, do Face(-1.5708) then 3)
  ::V(3, do Say("blue cone spotted") then 4)
  ::V(4, end)
  ::nil)
