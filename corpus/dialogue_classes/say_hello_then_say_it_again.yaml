name: say hello then say it again
tags: [reading, repeat, say, pronoun]
world: office
turns:
  - "say hello"
  - "say it again"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: say "hello"'}
  - {turn: 2, match: '^(?![\s\S]*say "it again")'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
