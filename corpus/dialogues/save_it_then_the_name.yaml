# "save it" with no name: the robot asks, and the next words are the name
name: save it then the name
tags: [act_save, act_use_task, turn]
world: office
turns:
  - "turn left"
  - "ok save it"
  - "left hand"
  - "go to the lab and then left hand please"
  - "that is all"
replies:
  - {turn: 2, match: '^What should I call it\?$'}
  - {turn: 3, match: '^Saved ''left hand'' \(1 step, .*\) and started a new task\.'}
  - {turn: 4, match: '^Using your task ''left hand''\. Added steps 1-2: go to the lab; turn 90° left\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: [left hand]
