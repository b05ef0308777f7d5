name: rather than driving until the crate just go there
tags: [act_replace, until, navigate]
world: office
turns:
  - "drive forward until you see the crate"
  - "take a photo"
  - "turn left"
  - "rather than driving until you see the crate, just go to the crate"
  - "thats all"
replies:
  - {turn: 4, match: 'Replaced step 1: move forward until I see the crate → go to the crate'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
