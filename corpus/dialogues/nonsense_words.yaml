name: nonsense words
tags: [bad_input, say]
world: office
turns:
  - "blorp fizzle wug"
  - "say hi"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow\. I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, end)
  ::nil)
