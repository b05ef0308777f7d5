name: places asked midway
tags: [session, places]
world: office
turns:
  - "go to the lab"
  - "what places do you know, again?"
  - "then the storeroom"
  - "done"
replies:
  - {turn: 2, match: '(?is)^(?=.*kitchen)(?=.*lab)(?=.*office)(?=.*hallway)(?=.*storeroom)'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: go to the storeroom'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("storeroom") then 3)
  ::V(3, end)
  ::nil)
