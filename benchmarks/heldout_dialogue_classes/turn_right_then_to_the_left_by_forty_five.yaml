name: turn right then to the left by forty five
tags: [reading, turn, degrees, new_step]
world: office
turns:
  - "turn right"
  - "now turn to the left by 45 degrees"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: turn 45° left'}
  - {turn: 2, match: '^(?![\s\S]*Changed)'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 0.7854, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
