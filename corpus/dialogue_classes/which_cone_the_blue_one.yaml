name: which cone the blue one
tags: [reading, landmark, colour, hole_landmark]
world: office
turns:
  - "go to the cone"
  - "the blue one"
  - "done"
replies:
  - {turn: 1, match: '(?i)red cone[\s\S]*blue cone|blue cone[\s\S]*red cone'}
  - {turn: 2, match: 'go to the blue cone'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, end)
  ::nil)
