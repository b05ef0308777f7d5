name: thirty degree turn twice more
tags: [act_repeat, turn, photo]
world: office
turns:
  - "turn right 30 degrees"
  - "do that twice more"
  - "take a photo"
  - "thats it"
replies:
  - {turn: 2, match: 'Added steps 2-3: turn 30° right; turn 30° right'}
  - {turn: 3, match: 'Added step 4: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -0.5236, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.5236, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, -0.5236, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
