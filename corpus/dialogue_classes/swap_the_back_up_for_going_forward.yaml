name: swap the back up for going forward
tags: [edits_change_not_add, replace, move, british]
world: office
turns:
  - "back up one metre"
  - "say beep"
  - "swap the back up for going forward two metres"
  - "done"
replies:
  - {turn: 3, match: '(Changed|Replaced) step 1: move back 1 m → move forward 2 m'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Say("beep") then 3)
  ::V(3, end)
  ::nil)
