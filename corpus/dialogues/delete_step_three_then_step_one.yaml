name: delete step three then step one
tags: [act_delete, wait, feet]
world: office
turns:
  - "move back 2 feet"
  - "turn left 90 degrees"
  - "wait 4 seconds"
  - "go to the door"
  - "delete step 3"
  - "and now delete step 1 too"
  - "that's it"
replies:
  - {turn: 5, match: 'Deleted step 3 \(wait 4 s\)'}
  - {turn: 6, match: 'Deleted step 1 \(move back 0\.61 m'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Navigate("door") then 3)
  ::V(3, end)
  ::nil)
