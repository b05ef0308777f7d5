name: please delete the kitchen that was never there
tags: [act_ask, act_delete, not_found, polite]
world: office
turns:
  - "Please go to the office."
  - "Then please face west."
  - "Could you please delete the part where you go to the kitchen?"
  - "Then take a photo, please."
  - "Thanks, that's the whole task."
replies:
  - {turn: 3, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:can.?t find|cannot find|couldn.?t find|no such|there is no|there.?s no|don.?t see|do not see|has no|not in the task|isn.?t in the task|don.?t have|do not have)'}
  - {turn: 4, match: 'Added step 3: take a photo'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Face(3.1416) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
