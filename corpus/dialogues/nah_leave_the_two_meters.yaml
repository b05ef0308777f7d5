name: nah leave the two meters
tags: [act_yes_no, move]
world: office
turns:
  - "go to the kitchen"
  - "move forward 2 meters"
  - "five meters"
  - "nah, leave it"
  - "that's it"
replies:
  - {turn: 4, match: '^OK, nothing changed\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
