name: photo corrected to all clear
tags: [act_instruction, act_correct, act_finish]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - 'no, not a photo, say "all clear" instead'
  - "that's it"
replies:
  - {turn: 3, match: 'Changed step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Say("all clear") then 3)
  ::V(3, end)
  ::nil)
