name: which way answered left please
tags: [act_answer, turn, move]
world: office
turns:
  - "turn"
  - "left please"
  - "go forward 1 meter"
  - "ok finished"
replies:
  - {turn: 1, match: 'Which way should I turn, left or right\?'}
  - {turn: 2, match: 'Step 1 is now: turn 90° left'}
  - {turn: 3, match: 'Added step 2: move forward 1 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
