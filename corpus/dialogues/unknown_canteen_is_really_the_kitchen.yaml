name: unknown canteen is really the kitchen
tags: [act_answer, navigate, say]
world: office
turns:
  - "go to the canteen"
  - "sorry — the kitchen, not the canteen"
  - "say lunch time"
  - "that's all"
replies:
  - {turn: 1, match: 'I don''t know a canteen here'}
  - {turn: 2, match: 'go to the kitchen'}
  - {turn: 3, match: 'Added step 2: say "lunch time"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("lunch time") then 3)
  ::V(3, end)
  ::nil)
