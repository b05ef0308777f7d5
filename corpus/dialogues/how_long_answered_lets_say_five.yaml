name: how long answered lets say five
tags: [act_answer, photo, wait]
world: office
turns:
  - "take a photo then wait"
  - "let's say five seconds"
  - "take another photo"
  - "that's the task"
replies:
  - {turn: 1, match: 'How long should I wait\?'}
  - {turn: 2, match: 'Step 2 is now: wait 5 s'}
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
