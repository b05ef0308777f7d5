name: sideways left and send a picture
tags: [do, move, photo]
world: office
turns:
  - "move to your left two meters"
  - "send me a picture"
  - "done"
replies:
  - {turn: 1, match: 'Move 2 m left'}
  - {turn: 2, match: 'Photo'}
  - {turn: 3, match: 'The task is complete'}
program: |
  P(V(1, do Move(0, 2, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
