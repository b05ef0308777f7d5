# The most common SCOUT pair: a distance in feet, then a photo.
name: five feet then a picture
tags: [do, move, photo, feet_degrees, end]
world: office
turns:
  - "move forward five feet"
  - "and take a picture"
  - "that's it"
replies:
  - {turn: 1, match: 'Added step 1: move forward 1\.52 m\.'}
  - {turn: 2, match: 'Added step 2: take a photo\.'}
  - {turn: 3, match: 'Done: that is the whole task \(2 steps\)\.'}
program: |
  P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
