name: swich steps one and two
tags: [repair_keeps_commands, swap, typo, say, navigate]
world: office
turns:
  - "say hi"
  - "go to the office"
  - "swich steps 1 and 2"
  - "done"
replies:
  - {turn: 3, match: '^(?![\s\S]*Added)'}
  - {turn: 3, match: '^(?![\s\S]*say "swich)'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("hi") then 3)
  ::V(3, end)
  ::nil)
