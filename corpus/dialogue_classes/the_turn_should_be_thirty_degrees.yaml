name: the turn should be thirty degrees
tags: [edits_change_not_add, value, turn, degrees]
world: office
turns:
  - "turn left 45 degrees"
  - "go forward 1 meter"
  - "actually the turn should be 30 degrees"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: turn 45° left → turn 30° left'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(0, 0, 0.5236, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
