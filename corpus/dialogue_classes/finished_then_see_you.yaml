name: finished then see you
tags: [session, bye, end_session]
world: office
turns:
  - "say hello"
  - "wait 3 seconds"
  - "that's it"
  - "see you"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 4, match: '(?i)\b(good ?bye|bye|see you)\b'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, end)
  ::nil)
