# The backing up replaces the forward move: the plan must not hold both.
name: swap the forward move for backing up
tags: [edits_change_not_add, replace, move, photo]
world: office
turns:
  - "move forward 3 metres"
  - "take a photo"
  - "swap the forward move for backing up two metres"
  - "done"
replies:
  - {turn: 3, match: '(Changed|Replaced) step 1: move forward 3 m → move back 2 m'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(-2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
