name: how far answered with a rough guess
tags: [act_answer, move, photo]
world: office
turns:
  - "go forward"
  - "um about three meters I guess"
  - "then take a photo"
  - "done thanks"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move forward 3 m'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
