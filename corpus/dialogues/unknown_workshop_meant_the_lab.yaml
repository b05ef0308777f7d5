name: unknown workshop meant the lab
tags: [act_answer, navigate, wait, say]
world: office
turns:
  - "head to the workshop"
  - "oh, I meant the lab"
  - "wait 3 seconds then say hello"
  - "all good, finished"
replies:
  - {turn: 1, match: 'I don''t know a workshop here'}
  - {turn: 2, match: 'go to the lab'}
  - {turn: 3, match: 'Added steps 2-3: wait 3 s; say "hello"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Say("hello") then 4)
  ::V(4, end)
  ::nil)
