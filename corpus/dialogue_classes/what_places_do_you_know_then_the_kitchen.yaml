name: what places do you know then the kitchen
tags: [session, places, act_help]
world: office
turns:
  - "what places do you know?"
  - "go to the kitchen"
  - "done"
replies:
  - {turn: 1, match: '(?is)^(?=.*kitchen)(?=.*lab)(?=.*office)(?=.*hallway)(?=.*storeroom)'}
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the kitchen'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, end)
  ::nil)
