name: repeat the last two for a zigzag
tags: [act_instruction, act_repeat, act_finish]
world: office
turns:
  - "move forward a meter"
  - "turn left"
  - "repeat the last two steps"
  - "done"
replies:
  - {turn: 1, match: 'move forward 1 m'}
  - {turn: 3, match: 'Added steps 3-4'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
