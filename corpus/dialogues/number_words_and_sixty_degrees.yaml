name: number words and sixty degrees
tags: [act_instruction, move, turn, say]
world: office
turns:
  - "go forward five metres"
  - "turn left 60 degrees"
  - "go forward two metres"
  - "say here I am"
  - "right, that's it"
replies:
  - {turn: 1, match: 'Added step 1: move forward 5 m'}
  - {turn: 2, match: 'Added step 2: turn 60° left'}
  - {turn: 3, match: 'Added step 3: move forward 2 m'}
  - {turn: 4, match: 'Added step 4: say "here I am"'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(5, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.0472, 0.5, 0.5) then 3)
  ::V(3, do Move(2, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Say("here I am") then 5)
  ::V(5, end)
  ::nil)
