name: spaces and tabs between steps
tags: [bad_input, say]
world: office
turns:
  - "say hi"
  - " \t "
  - "done"
replies:
  - {turn: 2, match: 'I''m listening\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
