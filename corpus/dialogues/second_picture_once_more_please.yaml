name: second picture once more please
tags: [act_repeat, photo]
world: office
turns:
  - "take a picture"
  - "once more please"
  - "that's us done"
replies:
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
