name: kill step two of three added at once
tags: [act_delete, photo, terse]
world: office
turns:
  - "go to the lab, take a picture, then turn left"
  - "then say bye"
  - "kill step two"
  - "all done"
replies:
  - {turn: 1, match: 'Added steps 1-3: go to the lab; take a photo; turn 90° left'}
  - {turn: 3, match: 'Deleted step 2 \(take a photo\)'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Say("bye") then 4)
  ::V(4, end)
  ::nil)
