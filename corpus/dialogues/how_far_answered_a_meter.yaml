name: how far answered a meter
tags: [act_answer, move, turn]
world: office
turns:
  - "drive forward and then turn left"
  - "a meter"
  - "ok that's all"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move forward 1 m'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
