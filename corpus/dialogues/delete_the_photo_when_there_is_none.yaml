name: delete the photo when there is none
tags: [act_ask, act_delete, not_found, photo]
world: office
turns:
  - "go to the kitchen"
  - "say hello"
  - "delete the photo"
  - "turn left"
  - "that's the task"
replies:
  - {turn: 3, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:can.?t find|cannot find|couldn.?t find|no such|there is no|there.?s no|don.?t see|do not see|has no|not in the task|isn.?t in the task|don.?t have|do not have)'}
  - {turn: 4, match: 'Added step 3: turn 90° left'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("hello") then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
