name: a different task asked politely
tags: [act_restart]
world: office
turns:
  - "could you go to the storeroom please"
  - "and then wait 5 seconds"
  - "hmm, actually, let's do a different task"
  - "please drive forward until you see the red cone"
  - "then please take a picture"
  - "that's all, thank you"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: move forward until I see the red cone\.'}
  - {turn: 5, match: 'Added step 2: take a photo\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
