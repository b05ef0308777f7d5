name: save two tasks one after the other
tags: [act_save]
world: office
turns:
  - "go to the red cone"
  - "take a photo"
  - "save this as red check"
  - "go to the blue cone"
  - "take a photo"
  - "save this as blue check"
  - "wait 2 seconds"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''red check'''}
  - {turn: 4, match: 'Added step 1: go to the blue cone\.'}
  - {turn: 6, match: 'Saved ''blue check'''}
  - {turn: 6, match: 'started a new task'}
  - {turn: 7, match: 'Added step 1: wait 2 s\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(2) then 2),
  V(2, end)
  ::nil)
tasks: [red check, blue check]
