name: make step one five feet instead
tags: [act_replace, move, feet]
world: office
turns:
  - "drive forward 2 feet"
  - "turn around"
  - "drive forward 2 feet"
  - "make step 1 five feet instead"
  - "that's it"
replies:
  - {turn: 4, match: '(Replaced|Changed) step 1: move forward 0\.61 m.*→ move forward 1\.52 m'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, do Move(0.6096, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
