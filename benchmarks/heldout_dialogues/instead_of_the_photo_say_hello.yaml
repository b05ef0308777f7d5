name: instead of the photo say hello
tags: [act_instruction, act_replace, act_finish]
world: office
turns:
  - "head to the hallway"
  - "snap a photo"
  - "turn left"
  - "instead of the photo, say hello"
  - "that is all"
replies:
  - {turn: 4, match: 'Replaced step 2'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
