name: sideways left and send a picture
tags: [do, move, photo]
world: office
turns:
  - "move to your left two meters"
  - "send me a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move left 2 m\.'}
  - {turn: 2, match: 'Added step 2: take a photo\.'}
  - {turn: 3, match: 'Done: that is the whole task \(2 steps\)\.'}
program: |
  P(V(1, do Move(0, 2, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
