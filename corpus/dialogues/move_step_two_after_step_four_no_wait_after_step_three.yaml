name: move step two after step four no wait after step three
tags: [act_move, photo, self_correction]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "turn left"
  - "go forward 2 metres"
  - "move step 2 after step 4, no wait, after step 3"
  - "ok finished"
replies:
  - {turn: 5, match: 'Moved step 2 \(take a photo\) after step 3'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
