name: the plan after an undo
tags: [act_readback]
world: office
turns:
  - "go to the hallway"
  - "turn around"
  - "undo"
  - "turn right"
  - "what's the plan"
  - "that's all"
replies:
  - {turn: 3, match: 'Undone: took out step 2'}
  - {turn: 5, match: '1\. Go to the hallway\.'}
  - {turn: 5, match: '2\. Turn 90° right\.'}
  - {turn: 5, match: '^(?![\s\S]*180)'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
