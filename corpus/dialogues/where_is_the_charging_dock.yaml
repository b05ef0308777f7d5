name: where is the charging dock
tags: [act_not_instruction, navigate, wait]
world: office
turns:
  - "where is the charging dock?"
  - "go to the charging dock"
  - "wait 5 seconds"
  - "I'm finished"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the charging dock'}
  - {turn: 3, match: 'Added step 2: wait 5 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, end)
  ::nil)
