name: charging dock wait and announce
tags: [act_instruction, navigate, wait, say]
world: office
turns:
  - "Drive to the charging dock."
  - "After that, wait ten seconds and then tell them I'm charging"
  - "thats all"
replies:
  - {turn: 1, match: 'Added step 1: go to the charging dock'}
  - {turn: 2, match: 'Added steps 2-3: wait 10 s; say "I''m charging"'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, do Say("I'm charging") then 4)
  ::V(4, end)
  ::nil)
