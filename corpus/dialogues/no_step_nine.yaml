name: no step nine
tags: [hole_step, goto, turn, photo]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "go back to step 9"
  - "1"
  - "that's all"
replies:
  - {turn: 3, match: 'There is no step 9: before this step the task had 2 steps\. Which step should I go back to\?'}
  - {turn: 4, match: 'Step 3 is now: go back to step 1\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, goto 1)
  ::nil)
