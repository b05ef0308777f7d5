name: not the kitchen the lab
tags: [edits_change_not_add, landmark, navigate]
world: office
turns:
  - "go to the kitchen"
  - "say good morning"
  - "not the kitchen, the lab"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 1: go to the kitchen → go to the lab'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, end)
  ::nil)
