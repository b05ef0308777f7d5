name: thanks twice around a wait
tags: [act_smalltalk, navigate, wait]
world: office
turns:
  - "go to the office"
  - "thanks"
  - "wait 4 seconds"
  - "thanks again"
  - "done for today"
replies:
  - {turn: 2, match: 'You''re welcome'}
  - {turn: 3, match: 'Added step 2: wait 4 s'}
  - {turn: 4, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Wait(4) then 3)
  ::V(3, end)
  ::nil)
