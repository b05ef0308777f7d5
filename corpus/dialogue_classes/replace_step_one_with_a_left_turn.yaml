name: replace step one with a left turn
tags: [numbering_and_replies, act_replace, turn, wait]
world: office
turns:
  - "wait 5 seconds"
  - "take a photo"
  - "replace step 1 with a left turn"
  - "done"
replies:
  - {turn: 3, match: 'Replaced step 1: wait 5 s → turn 90° left'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
