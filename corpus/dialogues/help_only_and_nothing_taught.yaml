name: help only and nothing taught
tags: [act_help, act_smalltalk]
world: office
turns:
  - "hello"
  - "what can you do?"
  - "ok thanks, maybe another time"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
program: null
