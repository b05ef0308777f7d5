name: is the kitchen far question
tags: [act_not_instruction, navigate, say]
world: office
turns:
  - "go to the kitchen"
  - "is the kitchen far from here?"
  - "say hello"
  - "good, that's everything"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: say "hello"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
