# "swap" is the edit word: it must not be read as "snap" (a photo).
name: swap steps one and three
tags: [repair_keeps_commands, swap, photo, say, navigate]
world: office
turns:
  - "go to the kitchen"
  - "say hello"
  - "take a photo"
  - "swap steps 1 and 3"
  - "done"
replies:
  - {turn: 4, match: '^(?![\s\S]*Added)'}
  - {turn: 4, match: '(?i)step 1[\s\S]*step 3|step 3[\s\S]*step 1'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Say("hello") then 3)
  ::V(3, do Navigate("kitchen") then 4)
  ::V(4, end)
  ::nil)
