name: the blue cone no the other one
tags: [reading, landmark, the_other_one, correction]
world: office
turns:
  - "go to the blue cone"
  - "hmm, no, the other one"
  - "done"
replies:
  - {turn: 2, match: 'go to the red cone'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("red cone") then 2),
  V(2, end)
  ::nil)
