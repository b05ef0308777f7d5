name: face wait photo in one sentence
tags: [act_instruction, face, wait, photo]
world: office
turns:
  - "Face north, wait 5 seconds, then take a picture."
  - "Then go forward 2 metres."
  - "That's all."
replies:
  - {turn: 1, match: 'Added steps 1-3: face north; wait 5 s; take a photo'}
  - {turn: 2, match: 'Added step 4: move forward 2 m'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
