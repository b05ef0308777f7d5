name: instead of the wait when there is no wait
tags: [act_ask, act_replace, not_found, wait]
world: office
turns:
  - "go forward 2 metres"
  - "take a photo"
  - "instead of the wait, turn left"
  - "that's it"
replies:
  - {turn: 3, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:can.?t find|cannot find|couldn.?t find|no such|there is no|there.?s no|don.?t see|do not see|has no|not in the task|isn.?t in the task|don.?t have|do not have)'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
