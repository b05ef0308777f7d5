name: what can you do first
tags: [abilities, turn]
world: office
turns:
  - "what can you do"
  - "turn left"
  - "done"
replies:
  - {turn: 1, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait\. You have not saved any tasks yet\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
