name: terse back and spin then pause
tags: [act_instruction, move, turn, wait]
world: office
turns:
  - "back 1 m, turn around"
  - "wait 2 s"
  - "end of task"
replies:
  - {turn: 1, match: 'Added steps 1-2: move back 1 m; turn 180° left \(turn around\)'}
  - {turn: 2, match: 'Added step 3: wait 2 s'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
