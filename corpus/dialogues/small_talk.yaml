name: small talk
tags: [bad_input, noise, turn]
world: office
turns:
  - "okay"
  - "yes"
  - "thanks a lot robot"
  - "how many doorways are there"
  - "turn right"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow, so I changed nothing\.'}
  - {turn: 2, match: 'Yes to what\?'}
  - {turn: 3, match: 'You''re welcome\.'}
  - {turn: 4, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
