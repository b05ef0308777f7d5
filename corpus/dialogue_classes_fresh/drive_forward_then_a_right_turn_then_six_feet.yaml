name: drive forward then a right turn then six feet
tags: [pending_question_yields, hole_distance, move, turn, degrees, feet, american, complete]
world: office
turns:
  - "drive forward"
  - "and then turn right 45 degrees"
  - "six feet"
  - "ok that's everything"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Added step 2: turn 45° right'}
  - {turn: 3, match: 'Step 1 is now: move forward 1\.8'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1.8288, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
