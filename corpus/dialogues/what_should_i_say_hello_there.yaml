name: what should i say hello there
tags: [hole_say, say]
world: office
turns:
  - "say"
  - "hello there"
  - "done"
replies:
  - {turn: 1, match: 'What should I say\?'}
  - {turn: 2, match: 'Step 1 is now: say "hello there"\.'}
program: |
  P(V(1, do Say("hello there") then 2),
  V(2, end)
  ::nil)
