name: right then turn right
tags: [reading, discourse_word, british, turn]
world: office
turns:
  - "right then, turn right"
  - "take a photo"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 90° right'}
  - {turn: 1, match: '^(?![\s\S]*Added steps)'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
