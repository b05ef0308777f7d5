name: now do the wiggle three times
tags: [reuse, act_use_task, repeat, degrees]
world: office
turns:
  - "turn left 20 degrees"
  - "turn right 20 degrees"
  - "save this as wiggle"
  - "now do the wiggle 3 times"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''wiggle'''}
  - {turn: 4, match: 'Using your task ''wiggle'''}
  - {turn: 4, match: 'Added steps 1-6'}
program: |
  P(V(1, do Move(0, 0, 0.3491, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.3491, 0.5, 0.5) then 3)
  ::V(3, do Move(0, 0, 0.3491, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, -0.3491, 0.5, 0.5) then 5)
  ::V(5, do Move(0, 0, 0.3491, 0.5, 0.5) then 6)
  ::V(6, do Move(0, 0, -0.3491, 0.5, 0.5) then 7)
  ::V(7, end)
  ::nil)
tasks: [wiggle]
