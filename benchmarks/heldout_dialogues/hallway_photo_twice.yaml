name: hallway photo twice
tags: [act_instruction, act_repeat, act_finish]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "do that again"
  - "ok that's it"
replies:
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
