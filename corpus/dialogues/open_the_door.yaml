name: open the door
tags: [hole_verb, photo]
world: office
turns:
  - "open the door"
  - "take a picture of the door"
  - "done"
replies:
  - {turn: 1, match: 'I can''t'}
  - {turn: 2, match: 'Added steps 1-2: turn to face the door; take a photo\.'}
program: |
  P(V(1, do LookAt("door") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
