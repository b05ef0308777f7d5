name: i cant dance
tags: [hole_verb, turn, photo]
world: office
turns:
  - "turn left"
  - "dance"
  - "take a picture"
  - "done"
replies:
  - {turn: 2, match: 'I can''t dance\. I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
  - {turn: 3, match: 'Added step 2: take a photo\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
