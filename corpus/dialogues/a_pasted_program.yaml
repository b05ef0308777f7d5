name: a pasted program
tags: [bad_input, turn]
world: office
turns:
  - "P(V(1, do Say(\"hi\") then 2), V(2, end)::nil)"
  - "turn left"
  - "done"
replies:
  - {turn: 1, match: 'That looks like a program, not an instruction\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
