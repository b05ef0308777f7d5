name: goodbye before anything
tags: [session, bye, end_session]
world: office
turns:
  - "hi there"
  - "goodbye"
replies:
  - {turn: 2, match: '(?i)\b(good ?bye|bye|see you)\b'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
program: null
