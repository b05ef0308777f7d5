name: which rooms are there
tags: [session, places, fillers]
world: office
turns:
  - "um, which rooms are there?"
  - "ok take me to the lab"
  - "done"
replies:
  - {turn: 1, match: '(?is)^(?=.*kitchen)(?=.*lab)(?=.*office)(?=.*hallway)(?=.*storeroom)'}
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, end)
  ::nil)
