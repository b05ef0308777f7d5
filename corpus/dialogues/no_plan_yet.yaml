name: no plan yet
tags: [read_back, show_program]
world: office
turns:
  - "what's the plan"
  - "show me the program"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'There is no plan yet\.'}
  - {turn: 2, match: 'There is no program yet\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
