name: good afternoon changed to good morning
tags: [act_correct, navigate, say]
world: office
turns:
  - "go to the lab"
  - "say good afternoon"
  - "no sorry, say good morning"
  - "we're finished"
replies:
  - {turn: 3, match: 'Changed step 2: say "good afternoon" → say "good morning"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, end)
  ::nil)
