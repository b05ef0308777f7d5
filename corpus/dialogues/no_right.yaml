name: no right
tags: [correction, turn, photo]
world: office
turns:
  - "take a picture"
  - "turn left"
  - "no, right"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 2: turn 90° left → turn 90° right\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
