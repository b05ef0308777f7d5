name: shouting
tags: [bad_input, turn, photo]
world: office
turns:
  - "TURN LEFT"
  - "TAKE A PICTURE"
  - "DONE"
replies:
  - {turn: 2, match: 'So far: Turn 90° left; Photo\.'}
  - {turn: 3, match: 'The task is complete'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
