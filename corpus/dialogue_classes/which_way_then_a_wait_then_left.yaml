name: which way then a wait then left
tags: [pending_question_yields, hole_direction, turn, wait]
world: office
turns:
  - "turn"
  - "then wait five seconds"
  - "left"
  - "that's it"
replies:
  - {turn: 1, match: 'Which way should I turn, left or right\?'}
  - {turn: 2, match: 'Added step 2: wait 5 s'}
  - {turn: 3, match: 'Step 1 is now: turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Wait(5) then 3)
  ::V(3, end)
  ::nil)
