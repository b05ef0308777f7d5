name: done then bye
tags: [session, bye, end_session]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "done"
  - "bye"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 4, match: '(?i)\b(good ?bye|bye|see you)\b'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
