name: red cone swapped for blue cone
tags: [act_correct, navigate, say]
world: office
turns:
  - "go to the red cone"
  - "no no, the blue cone"
  - "say ready"
  - "finished"
replies:
  - {turn: 2, match: 'Changed step 1: go to the red cone → go to the blue cone'}
  - {turn: 3, match: 'Added step 2: say "ready"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, do Say("ready") then 3)
  ::V(3, end)
  ::nil)
