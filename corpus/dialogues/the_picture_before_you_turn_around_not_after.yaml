name: the picture before you turn around not after
tags: [act_move, photo, wordy]
world: office
turns:
  - "go to the lab"
  - "turn around"
  - "take a picture"
  - "say all clear"
  - "I think the picture should really be taken before you turn around, not after."
  - "Right, that's the complete task."
replies:
  - {turn: 5, match: 'Moved step 3 \(take a photo\) before step 2'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
  ::V(4, do Say("all clear") then 5)
  ::V(5, end)
  ::nil)
