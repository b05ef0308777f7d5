name: swap the first and last steps
tags: [repair_keeps_commands, swap, move, turn, wait, british]
world: office
turns:
  - "move forward 1 metre"
  - "turn right"
  - "wait 5 seconds"
  - "swap the first and last steps"
  - "done"
replies:
  - {turn: 4, match: '^(?![\s\S]*Added)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(5) then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
