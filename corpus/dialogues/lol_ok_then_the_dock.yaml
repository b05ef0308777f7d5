name: lol ok then the dock
tags: [act_smalltalk, turn, navigate]
world: office
turns:
  - "turn around"
  - "lol ok"
  - "go to the charging dock"
  - "that's the job done"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: go to the charging dock'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Navigate("charging dock") then 3)
  ::V(3, end)
  ::nil)
