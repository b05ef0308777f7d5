name: change the second picture into a wait
tags: [act_replace, photo, wait, ordinal]
world: office
turns:
  - "go to the shovel"
  - "take a picture"
  - "go to the hard hats"
  - "take a picture"
  - "change the second picture into a 3 second wait"
  - "done, thanks"
replies:
  - {turn: 5, match: 'Replaced step 4: take a photo → wait 3 s'}
program: |
  P(V(1, do Navigate("shovel") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("hard hats") then 4)
  ::V(4, do Wait(3) then 5)
  ::V(5, end)
  ::nil)
