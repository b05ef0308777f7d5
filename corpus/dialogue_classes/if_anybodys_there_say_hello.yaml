name: if anybodys there say hello
tags: [reading, if, asked, say]
world: office
turns:
  - "go to the kitchen"
  - "if anybody's there, say hello"
  - "nothing"
  - "done"
replies:
  - {turn: 2, match: '^(?![\s\S]*say "hello" to)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Asked("is anybody there?") then 3 else 4)
  ::V(3, do Say("hello") then 4)
  ::V(4, end)
  ::nil)
