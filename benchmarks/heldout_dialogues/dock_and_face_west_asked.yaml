name: dock and face west asked
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "go to the charging dock"
  - "then face"
  - "west"
  - 'say "docked and ready"'
  - "that's it for this one"
replies:
  - {turn: 2, match: 'Which way should I face'}
  - {turn: 3, match: 'Step 2 is now: face west'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Face(3.1416) then 3)
  ::V(3, do Say("docked and ready") then 4)
  ::V(4, end)
  ::nil)
