name: office round then quit
tags: [session, bye, end_session, terse]
world: office
turns:
  - "go to the office"
  - "say morning all"
  - "that's all for now"
  - "quit"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
  - {turn: 4, match: '(?i)\b(good ?bye|bye|see you)\b'}
  - {turn: 4, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("morning all") then 3)
  ::V(3, end)
  ::nil)
