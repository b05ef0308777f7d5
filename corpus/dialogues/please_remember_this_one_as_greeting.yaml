name: please remember this one as greeting
tags: [act_save]
world: office
turns:
  - "go to the door"
  - "say welcome"
  - "please remember this one as greeting"
  - "thanks"
  - "go to the lab"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''greeting'''}
  - {turn: 3, match: 'started a new task'}
  - {turn: 4, match: '^(?![\s\S]*Added)'}
  - {turn: 5, match: 'Added step 1: go to the lab\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
tasks: [greeting]
