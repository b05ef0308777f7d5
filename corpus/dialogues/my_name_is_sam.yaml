name: my name is sam
tags: [act_not_instruction, navigate, say]
world: office
turns:
  - "my name is Sam"
  - "go to the hallway"
  - "say hi Sam"
  - "thats all"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the hallway'}
  - {turn: 3, match: 'Added step 2: say "hi Sam"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Say("hi Sam") then 3)
  ::V(3, end)
  ::nil)
