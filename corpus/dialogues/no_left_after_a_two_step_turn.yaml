name: no left after a two step turn
tags: [act_correct, act_instruction, move, turn, photo]
world: office
turns:
  - "move forward 2 meters and then turn right 90 degrees"
  - "no, left"
  - "take a picture please"
  - "ok finish"
replies:
  - {turn: 1, match: 'Added steps 1-2: move forward 2 m; turn 90° right'}
  - {turn: 2, match: 'Changed step 2: turn 90° right → turn 90° left'}
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
