name: when you see the water bottle
tags: [do_until, visible, photo, feet_degrees]
world: office
turns:
  - "every five feet, look for the water bottle, and when you see it take a picture"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-2: move forward until I see the water bottle; take a photo\.'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
