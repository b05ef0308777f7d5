name: undo after a change names the step
tags: [numbering_and_replies, act_correct, act_undo, british]
world: office
turns:
  - "move forward 2 metres"
  - "say ready"
  - "actually make the move 3 metres"
  - "undo"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: move forward 2 m → move forward 3 m'}
  - {turn: 4, match: 'Undone: changed step 1'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Say("ready") then 3)
  ::V(3, end)
  ::nil)
