name: left turn and again
tags: [act_repeat, turn, move]
world: office
turns:
  - "turn left 90 degrees"
  - "and again"
  - "go forward 1 meter"
  - "nothing more, you're done"
replies:
  - {turn: 2, match: 'Added step 2: turn 90° left'}
  - {turn: 3, match: 'Added step 3: move forward 1 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
