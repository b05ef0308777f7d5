name: delete step two no sorry step one
tags: [act_delete, say, self_correction]
world: office
turns:
  - "say good morning"
  - "go to the lab"
  - "take a pic"
  - "delete step 2, no sorry, step 1"
  - "ok done"
replies:
  - {turn: 4, match: 'Deleted step 1 \(say "good morning"\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
