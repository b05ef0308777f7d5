name: show me the code after a correction
tags: [act_show]
world: office
turns:
  - "go to the kitchen"
  - "sorry, I meant the lab"
  - "show me the code"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 1: go to the kitchen → go to the lab\.'}
  - {turn: 3, match: 'P\(V\(1, do Navigate\("lab"\) then 2\)'}
  - {turn: 3, match: '^(?![\s\S]*kitchen)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
tasks: []
