name: wordy lab visit facing north
tags: [act_instruction, act_finish]
world: office
turns:
  - "so what I'd like you to do first is head over to the lab"
  - "and once you're there, um, turn to face north"
  - 'and then say "lab check complete"'
  - "that should be everything, thank you"
replies:
  - {turn: 1, match: 'Added step 1'}
  - {turn: 2, match: 'Added step 2'}
  - {turn: 3, match: 'Added step 3: say "lab check complete"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Face(1.5708) then 3)
  ::V(3, do Say("lab check complete") then 4)
  ::V(4, end)
  ::nil)
