name: go foward two metres
tags: [repair_keeps_commands, typo, move, photo]
world: office
turns:
  - "go foward two metres"
  - "take a photo"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 2 m'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
