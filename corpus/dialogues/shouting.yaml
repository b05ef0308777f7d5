name: shouting
tags: [bad_input, turn, photo]
world: office
turns:
  - "TURN LEFT"
  - "TAKE A PICTURE"
  - "DONE"
replies:
  - {turn: 2, match: 'Added step 2: take a photo\.'}
  - {turn: 3, match: 'Done: that is the whole task \(2 steps\)\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
