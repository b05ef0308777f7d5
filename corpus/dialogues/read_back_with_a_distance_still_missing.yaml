name: read back with a distance still missing
tags: [act_readback]
world: office
turns:
  - "go to the hallway"
  - "move forward"
  - "what have we got so far?"
  - "2 meters"
  - "done"
replies:
  - {turn: 2, match: 'How far'}
  - {turn: 3, match: '1\. Go to the hallway\.'}
  - {turn: 3, match: 'forward — how far\?'}
  - {turn: 4, match: 'Step 2 is now: move forward 2 m\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
