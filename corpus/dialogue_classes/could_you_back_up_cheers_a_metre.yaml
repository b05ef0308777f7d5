name: could you back up cheers a metre
tags: [pending_question_yields, hole_distance, move, photo, british, polite, complete]
world: office
turns:
  - "could you back up"
  - "cheers, then take a photo"
  - "erm, a metre"
  - "that's the lot"
replies:
  - {turn: 1, match: 'How far should I move back'}
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Step 1 is now: move back 1 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
