name: how far then a photo then three metres
tags: [pending_question_yields, hole_distance, move, photo, fillers, british]
world: office
turns:
  - "um, move forward"
  - "oh and take a picture after that"
  - "three metres"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Added step 2: take a photo'}
  - {turn: 3, match: 'Step 1 is now: move forward 3 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
