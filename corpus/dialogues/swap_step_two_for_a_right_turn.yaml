name: swap step two for a right turn
tags: [act_replace, turn, say]
world: office
turns:
  - "go to the lab"
  - "say hello"
  - "take a picture"
  - "swap step two for a right turn"
  - "that's it"
replies:
  - {turn: 4, match: 'Replaced step 2: say "hello" → turn 90° right'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
