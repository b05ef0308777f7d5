name: done then quit
tags: [session, quit, end_session, terse]
world: office
turns:
  - "turn left"
  - "done"
  - "quit"
replies:
  - {turn: 2, match: 'Done: that is the whole task'}
  - {turn: 3, match: '(?i)\b(good ?bye|bye|see you|session)\b'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
