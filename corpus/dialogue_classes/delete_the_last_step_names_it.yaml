name: delete the last step names it
tags: [numbering_and_replies, act_delete, say]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "say cheese"
  - "delete the last step"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 3 \(say "cheese"\)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
