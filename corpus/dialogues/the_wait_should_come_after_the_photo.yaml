name: the wait should come after the photo
tags: [act_move, wait, photo]
world: office
turns:
  - "go to the office"
  - "wait 4 seconds"
  - "take a picture"
  - "go to the hallway"
  - "the wait should come after the photo"
  - "finished"
replies:
  - {turn: 5, match: 'Moved step 2 \(wait 4 s\) after step 3'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Wait(4) then 4)
  ::V(4, do Navigate("hallway") then 5)
  ::V(5, end)
  ::nil)
