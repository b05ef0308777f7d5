name: what else can you do in the kitchen
tags: [act_help, navigate, say]
world: office
turns:
  - "go to the kitchen"
  - "what else can you do?"
  - "then say hello"
  - "no more steps"
replies:
  - {turn: 2, match: 'I can move, turn, face a direction'}
  - {turn: 3, match: 'Added step 2: say "hello"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
