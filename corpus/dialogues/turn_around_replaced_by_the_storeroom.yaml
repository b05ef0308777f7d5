name: turn around replaced by the storeroom
tags: [act_correct, turn, navigate, photo]
world: office
turns:
  - "turn around"
  - "actually, go to the storeroom instead"
  - "and take a photo"
  - "that's it then"
replies:
  - {turn: 2, match: 'Changed step 1: turn 180° left \(turn around\) → go to the storeroom'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
