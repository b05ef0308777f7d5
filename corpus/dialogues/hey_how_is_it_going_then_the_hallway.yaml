name: hey how is it going then the hallway
tags: [act_smalltalk, act_instruction, navigate, say]
world: office
turns:
  - "hey, how's it going"
  - "could you go to the hallway please"
  - "cheers"
  - "and then say hello everyone"
  - "the end"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the hallway'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 4, match: 'Added step 2: say "hello everyone"'}
  - {turn: 4, match: 'What should I do next\?'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Say("hello everyone") then 3)
  ::V(3, end)
  ::nil)
