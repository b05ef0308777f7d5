# Every question got its answer, so the session ends with a complete program.
name: every question answered in turn
tags: [pending_question_yields, hole_distance, hole_direction, hole_wait, complete]
world: office
turns:
  - "move forward"
  - "two metres"
  - "turn"
  - "right"
  - "wait"
  - "four seconds"
  - "done"
replies:
  - {turn: 2, match: 'Step 1 is now: move forward 2 m'}
  - {turn: 4, match: 'Step 2 is now: turn 90° right'}
  - {turn: 6, match: 'Step 3 is now: wait 4 s'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Wait(4) then 4)
  ::V(4, end)
  ::nil)
