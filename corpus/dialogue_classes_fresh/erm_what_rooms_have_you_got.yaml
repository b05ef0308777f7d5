name: erm what rooms have you got
tags: [session, places, british, fillers]
world: office
turns:
  - "erm, what rooms have you got?"
  - "lovely, go to the office then"
  - "done"
replies:
  - {turn: 1, match: '(?is)^(?=.*kitchen)(?=.*lab)(?=.*office)(?=.*hallway)(?=.*storeroom)'}
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the office'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, end)
  ::nil)
