name: sideways left then right and all clear
tags: [act_instruction, move, say]
world: office
turns:
  - "move left 2 metres"
  - "now move right 1 metre"
  - "and say all clear"
  - "that's it for this one"
replies:
  - {turn: 1, match: 'Added step 1: move left 2 m'}
  - {turn: 2, match: 'Added step 2: move right 1 m'}
  - {turn: 3, match: 'Added step 3: say "all clear"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 2, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, -1, 0, 0.5, 0.5) then 3)
  ::V(3, do Say("all clear") then 4)
  ::V(4, end)
  ::nil)
