name: finish while asked what to say
tags: [act_finish]
world: office
turns:
  - "go to the office"
  - "say something"
  - "done"
  - "welcome to the office"
  - "done"
replies:
  - {turn: 2, match: 'What should I say'}
  - {turn: 3, match: '(?i)what should I say'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
  - {turn: 4, match: 'Step 2 is now: say "welcome to the office"\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("welcome to the office") then 3)
  ::V(3, end)
  ::nil)
tasks: []
