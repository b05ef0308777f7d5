name: swap steps one and two round would you
tags: [repair_keeps_commands, swap, british, polite]
world: office
turns:
  - "say morning"
  - "go to the kitchen"
  - "swap steps one and two round, would you"
  - "ta, that's it"
replies:
  - {turn: 3, match: '^(?![\s\S]*Added)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("morning") then 3)
  ::V(3, end)
  ::nil)
