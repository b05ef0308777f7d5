name: nonsense words
tags: [bad_input, say]
world: office
turns:
  - "blorp fizzle wug"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow, so I changed nothing\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
