name: nothing to save
tags: [named_task]
world: office
turns:
  - "save this as nothing much"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'There is nothing to save yet\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
tasks: []
