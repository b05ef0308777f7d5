name: all done see ya
tags: [session, bye, end_session, british]
world: office
turns:
  - "go to the kitchen"
  - "say coffee is ready"
  - "all done"
  - "i'm off, see ya"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 4, match: '(?i)\b(good ?bye|bye|see you|session)\b'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("coffee is ready") then 3)
  ::V(3, end)
  ::nil)
