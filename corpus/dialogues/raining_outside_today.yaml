name: raining outside today
tags: [act_not_instruction, face, wait]
world: office
turns:
  - "face east"
  - "it's raining outside today"
  - "wait 10 seconds"
  - "we're all done"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: wait 10 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Wait(10) then 3)
  ::V(3, end)
  ::nil)
