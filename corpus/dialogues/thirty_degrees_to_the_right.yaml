name: thirty degrees to the right
tags: [act_answer, move, turn, photo]
world: office
turns:
  - "go forward 4 feet then turn 30 degrees"
  - "to the right"
  - "take a photo"
  - "that's it, thanks"
replies:
  - {turn: 1, match: 'Which way should I turn 30 degrees, left or right\?'}
  - {turn: 2, match: 'Step 2 is now: turn 30° right'}
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.5236, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
