name: same again for the photo
tags: [act_repeat, move, photo]
world: office
turns:
  - "go forward 3 feet"
  - "take a photo"
  - "same again"
  - "all set, that's it"
replies:
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
