name: actually no say hello
tags: [selfcorrection, say, photo]
world: office
turns:
  - "take a picture, actually no, say hello"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: say "hello"\.'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, end)
  ::nil)
