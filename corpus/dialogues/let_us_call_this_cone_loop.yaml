name: let us call this cone loop
tags: [act_save]
world: office
turns:
  - "go to the red cone"
  - "go to the blue cone"
  - "go to the red cone"
  - "let's call this cone loop"
  - "take a photo"
  - "done"
replies:
  - {turn: 4, match: 'Saved ''cone loop'''}
  - {turn: 4, match: 'started a new task'}
  - {turn: 5, match: 'Added step 1: take a photo\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
tasks: [cone loop]
