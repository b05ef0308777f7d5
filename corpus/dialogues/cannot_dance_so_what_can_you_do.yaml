name: cannot dance so what can you do
tags: [act_help, act_not_instruction, navigate, say]
world: office
turns:
  - "go to the hallway"
  - "now dance"
  - "ok, what can you do then?"
  - "fine, say hello"
  - "I think we're done"
replies:
  - {turn: 2, match: 'I can''t dance'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'I can move, turn'}
  - {turn: 4, match: 'Added step 2: say "hello"'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
