name: filler words feet and a left turn
tags: [act_instruction, move, turn, photo]
world: office
turns:
  - "so like, uh, drive forward three feet and then turn left"
  - "and um take a picture"
  - "ok I think that's it"
replies:
  - {turn: 1, match: 'Added steps 1-2: move forward 0\.91 m.*turn 90° left'}
  - {turn: 2, match: 'Added step 3: take a photo'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
