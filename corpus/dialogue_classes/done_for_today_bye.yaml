name: done for today bye
tags: [session, bye, end_session, british]
world: office
turns:
  - "turn around"
  - "go to the office"
  - "that's everything"
  - "right, I'm done for today, bye"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 4, match: '(?i)\b(good ?bye|bye|see you)\b'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, end)
  ::nil)
