name: say cheese becomes a photo
tags: [act_correct, move, say, photo]
world: office
turns:
  - "go forward 1 metre"
  - "say cheese"
  - "actually, take a photo instead"
  - "and we're finished"
replies:
  - {turn: 2, match: 'Added step 2: say "cheese"'}
  - {turn: 3, match: 'Changed step 2: say "cheese" → take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
