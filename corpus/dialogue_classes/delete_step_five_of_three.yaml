name: delete step five of three
tags: [numbering_and_replies, act_delete, past_end]
world: office
turns:
  - "turn left"
  - "take a photo"
  - "say hi"
  - "delete step 5"
  - "done"
replies:
  - {turn: 4, match: 'There is no step 5'}
  - {turn: 4, match: '^(?![\s\S]*Deleted)'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("hi") then 4)
  ::V(4, end)
  ::nil)
