name: swap step three no i mean step four
tags: [act_replace, photo, self_correction]
world: office
turns:
  - "go to the red cone"
  - "turn right"
  - "go to the blue cone"
  - "wait 2 seconds"
  - "swap step 3 for a photo, no I mean step 4"
  - "alright finished"
replies:
  - {turn: 5, match: 'Replaced step 4: wait 2 s → take a photo'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Navigate("blue cone") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
