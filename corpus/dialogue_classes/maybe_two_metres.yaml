name: maybe two metres
tags: [session, hedge, hole_distance, move, british]
world: office
turns:
  - "go forward"
  - "maybe two metres?"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: '^(?![\s\S]*How far should I move forward, or until what)'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
