name: finish while asked how far
tags: [act_finish]
world: office
turns:
  - "go to the hallway"
  - "move forward"
  - "that's all"
  - "3 meters"
  - "ok, that's all"
replies:
  - {turn: 2, match: 'How far'}
  - {turn: 3, match: '(?i)how far'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
  - {turn: 4, match: 'Step 2 is now: move forward 3 m\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(3, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
