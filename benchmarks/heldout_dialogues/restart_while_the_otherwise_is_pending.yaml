name: restart while the otherwise is pending
tags: [act_instruction, act_restart, act_finish]
world: office
turns:
  - "if you see the crate say crate"
  - "never mind, start over"
  - "go to the crate"
  - "take a photo"
  - "done"
replies:
  - {turn: 2, match: 'Started over'}
  - {turn: 3, match: 'Added step 1'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
