name: nothing to run
tags: [run]
world: office
turns:
  - "go"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'There is nothing to run yet\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
