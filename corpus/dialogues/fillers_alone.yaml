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
  - {turn: 1, match: 'That is not an instruction I can follow\. I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
  - {turn: 3, match: 'That is not an instruction I can follow\. I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
  - {turn: 4, match: 'Move 0\.61 m'}
program: |
  P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
