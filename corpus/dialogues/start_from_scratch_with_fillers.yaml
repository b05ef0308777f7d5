name: start from scratch with fillers
tags: [act_restart]
world: office
turns:
  - "um, go to the hallway"
  - "uh, and then turn right"
  - "hmm, no, let's start from scratch"
  - "ok, um, go to the office"
  - "and say good morning everyone"
  - "and that's it"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the office\.'}
  - {turn: 5, match: 'say "good morning everyone"'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("good morning everyone") then 3)
  ::V(3, end)
  ::nil)
tasks: []
