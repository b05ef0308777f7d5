name: ahead of the turn say ready
tags: [act_insert, say, turn]
world: office
turns:
  - "go to the lab"
  - "turn left"
  - "take a picture"
  - "ahead of the turn, say ready"
  - "that's it"
replies:
  - {turn: 4, match: 'Inserted before step 2: say "ready"'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("ready") then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
