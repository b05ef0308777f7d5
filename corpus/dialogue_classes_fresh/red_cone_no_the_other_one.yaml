# The world has two cones: "the other one" is the blue cone, and the step is changed, not added to.
name: red cone no the other one
tags: [reading, landmark, other_one, navigate, polite]
world: office
turns:
  - "head to the red cone please"
  - "sorry, no, the other one"
  - "done"
replies:
  - {turn: 2, match: 'go to the blue cone'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("blue cone") then 2),
  V(2, end)
  ::nil)
