name: what landmarks do you know
tags: [session, places, landmarks]
world: office
turns:
  - "what landmarks do you know?"
  - "go to the crate"
  - "done"
replies:
  - {turn: 1, match: '(?is)^(?=.*crate)(?=.*blue cone)(?=.*barista)'}
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
program: |
  P(V(1, do Navigate("crate") then 2),
  V(2, end)
  ::nil)
