name: delete step 2
tags: [delete_step, turn, photo, move]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "move forward one meter"
  - "delete step 2"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 2 \(take a photo\)\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
