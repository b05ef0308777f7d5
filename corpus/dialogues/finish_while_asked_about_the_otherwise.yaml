# "that's it" while asked what to do otherwise: nothing otherwise, and the task is finished
name: finish while asked about the otherwise
tags: [act_finish]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista say good morning"
  - "that's it"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 3, match: 'All right: nothing otherwise, and that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("good morning") then 4)
  ::V(4, end)
  ::nil)
tasks: []
