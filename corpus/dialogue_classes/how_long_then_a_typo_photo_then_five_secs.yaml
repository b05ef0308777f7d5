name: how long then a typo photo then five secs
tags: [pending_question_yields, hole_wait, wait, photo, typo, complete]
world: office
turns:
  - "wait"
  - "tke a photo"
  - "five secs"
  - "done"
replies:
  - {turn: 1, match: 'How long should I wait\?'}
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Step 1 is now: wait 5 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
