name: two photos with a wait asked
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "take a photo"
  - "now wait"
  - "3 seconds i guess"
  - "take another photo"
  - "ok finished"
replies:
  - {turn: 2, match: 'How long'}
  - {turn: 3, match: 'Step 2 is now: wait 3 s'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
