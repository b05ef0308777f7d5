name: what kinds of things do you understand
tags: [act_help, turn, loop]
world: office
turns:
  - "turn right 90 degrees"
  - "what kinds of things do you understand?"
  - "go forward until you see the door"
  - "and that's it"
replies:
  - {turn: 2, match: 'I can move, turn'}
  - {turn: 3, match: 'Added step 2: move forward until I see the door'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Visible("door") then 3)
  ::V(3, end)
  ::nil)
