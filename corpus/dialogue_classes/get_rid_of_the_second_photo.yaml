name: get rid of the second photo
tags: [numbering_and_replies, act_delete, ordinal, photo]
world: office
turns:
  - "take a photo"
  - "turn around"
  - "take a photo"
  - "get rid of the second photo"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 3 \(take a photo\)'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
