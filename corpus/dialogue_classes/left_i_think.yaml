name: left i think
tags: [session, hedge, hole_direction, turn]
world: office
turns:
  - "turn"
  - "left, I think?"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I turn, left or right\?'}
  - {turn: 2, match: '^(?![\s\S]*Which way should I turn)'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
