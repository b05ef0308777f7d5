name: undo a distance correction
tags: [act_instruction, act_undo, act_correct, act_finish]
world: office
turns:
  - "move forward 3 feet"
  - "no, 5 feet"
  - "hmm actually undo that"
  - "then turn around"
  - "all done"
replies:
  - {turn: 2, match: 'Changed step 1'}
  - {turn: 3, match: 'Undone'}
  - {turn: 4, match: 'Added step 2'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
