name: done before anything
tags: [bad_input, end, say]
world: office
turns:
  - "done"
  - "say hi"
  - "that's all"
replies:
  - {turn: 1, match: 'There is nothing to finish yet\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
