name: before the wait when there is no wait
tags: [act_ask, act_insert, not_found, wait]
world: office
turns:
  - "go to the storeroom"
  - "turn around"
  - "before the wait, take a photo"
  - "go to the lab"
  - "that's all"
replies:
  - {turn: 3, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:can.?t find|cannot find|couldn.?t find|no such|there is no|there.?s no|don.?t see|do not see|has no|not in the task|isn.?t in the task|don.?t have|do not have)'}
  - {turn: 4, match: 'Added step 3: go to the lab'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
