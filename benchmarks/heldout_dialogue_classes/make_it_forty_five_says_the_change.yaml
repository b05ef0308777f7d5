name: make it forty five says the change
tags: [numbering_and_replies, act_correct, turn, degrees]
world: office
turns:
  - "turn left"
  - "make it 45 degrees"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 1: turn 90° left → turn 45° left'}
program: |
  P(V(1, do Move(0, 0, 0.7854, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
