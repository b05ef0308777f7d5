name: fillers alone
tags: [bad_input, noise, move, feet_degrees]
world: office
turns:
  - "uh"
  - "hmm let me think"
  - "so um"
  - "move forward two feet"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow, so I changed nothing\.'}
  - {turn: 3, match: 'That is not an instruction I can follow, so I changed nothing\.'}
  - {turn: 4, match: 'Added step 1: move forward 0\.61 m\.'}
program: |
  P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
