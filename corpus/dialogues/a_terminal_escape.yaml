name: a terminal escape
tags: [bad_input, say]
world: office
turns:
  - "\x1b[2J"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow\. I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
