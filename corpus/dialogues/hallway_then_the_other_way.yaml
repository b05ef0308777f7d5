name: hallway then the other way
tags: [act_correct, navigate, turn, move]
world: office
turns:
  - "go to the hallway and turn left"
  - "no, the other way"
  - "go forward 2 m"
  - "that's the task"
replies:
  - {turn: 2, match: 'Changed step 2: turn 90° left → turn 90° right'}
  - {turn: 3, match: 'Added step 3: move forward 2 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(2, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
