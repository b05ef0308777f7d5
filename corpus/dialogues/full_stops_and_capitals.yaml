name: full stops and capitals
tags: [noise, move, turn, feet_degrees]
world: office
turns:
  - "move forward three feet."
  - "Turn left."
  - "Done."
replies:
  - {turn: 3, match: 'Done: that is the whole task \(2 steps\)\.'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
