name: kitchen or actually the lab
tags: [do, navigate, selfcorrection]
world: office
turns:
  - "go to the kitchen, or actually the lab"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: go to the lab\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
