name: the turn should be left not right
tags: [edits_change_not_add, direction, turn, photo]
world: office
turns:
  - "turn right"
  - "take a photo"
  - "the turn should be left not right"
  - "done"
replies:
  - {turn: 3, match: '(Changed|Replaced) step 1: turn 90° right → turn 90° left'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
