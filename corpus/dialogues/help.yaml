name: help
tags: [abilities]
world: office
turns:
  - "help"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
