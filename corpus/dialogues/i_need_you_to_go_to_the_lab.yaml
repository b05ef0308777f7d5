name: i need you to go to the lab
tags: [do, navigate, photo, noise]
world: office
turns:
  - "okay robot um I need you to go to the lab and uh take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: go to the lab; take a photo\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
