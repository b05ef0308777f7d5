name: again and again backing up a foot
tags: [act_repeat, move, turn]
world: office
turns:
  - "back up 1 foot"
  - "again"
  - "again"
  - "turn around"
  - "that's everything"
replies:
  - {turn: 2, match: 'Added step 2: move back 0\.3'}
  - {turn: 3, match: 'Added step 3: move back 0\.3'}
  - {turn: 4, match: 'Added step 4: turn 180° left \(turn around\)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(-0.3048, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(-0.3048, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(-0.3048, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
