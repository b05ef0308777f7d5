name: which way thirty then the lab then left
tags: [pending_question_yields, hole_direction, turn, navigate, degrees, complete]
world: office
turns:
  - "turn 30 degrees"
  - "go to the lab"
  - "left"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I turn 30 degrees, left or right\?'}
  - {turn: 2, match: 'Added step 2: go to the lab'}
  - {turn: 3, match: 'Step 1 is now: turn 30° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 0.5236, 0.5, 0.5) then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, end)
  ::nil)
