name: just chatting nothing taught
tags: [act_not_instruction, act_smalltalk]
world: office
turns:
  - "hey"
  - "nice office you've got here"
  - "never mind, bye"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
program: null
