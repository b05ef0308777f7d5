name: cannot fly so go to the office
tags: [act_not_instruction, navigate, photo]
world: office
turns:
  - "fly to the office"
  - "ok, go to the office then"
  - "then take a photo"
  - "ok that is the task"
replies:
  - {turn: 1, match: 'I can''t fly'}
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the office'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
