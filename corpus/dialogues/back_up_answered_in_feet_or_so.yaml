name: back up answered in feet or so
tags: [act_answer, move, turn]
world: office
turns:
  - "back up"
  - "like two feet or so"
  - "turn right"
  - "and that's everything"
replies:
  - {turn: 2, match: 'Step 1 is now: move back 0\.61 m'}
  - {turn: 3, match: 'Added step 2: turn 90° right'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
