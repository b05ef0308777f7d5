name: instead of the photo say cheese
tags: [act_replace, photo, say]
world: office
turns:
  - "head to the office"
  - "snap a photo"
  - "wait 2 seconds"
  - "instead of the photo, say cheese"
  - "ok that's the whole thing"
replies:
  - {turn: 4, match: 'Replaced step 2: take a photo → say "cheese"'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("cheese") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
