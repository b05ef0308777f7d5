name: wait shortened to five
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "take a pic"
  - "wait 10 seconds"
  - "hmm make that 5"
  - "then go to the lab door"
  - "ok we're done"
replies:
  - {turn: 3, match: 'Changed step 2'}
  - {turn: 4, match: 'Added step 3: go to the lab door'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Navigate("lab door") then 4)
  ::V(4, end)
  ::nil)
