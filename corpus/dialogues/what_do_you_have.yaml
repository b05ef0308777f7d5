name: what do you have
tags: [read_back, navigate, say]
world: office
turns:
  - "go to the charging dock"
  - "say I am home"
  - "what do you have"
  - "done"
replies:
  - {turn: 3, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Say("I am home") then 3)
  ::V(3, end)
  ::nil)
