name: the red cone no the other cone
tags: [reading, landmark, the_other_one, do_until]
world: office
turns:
  - "drive forward until you see the red cone"
  - "no, the other cone"
  - "done"
replies:
  - {turn: 2, match: 'move forward until I see the blue cone'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
  V(2, end)
  ::nil)
