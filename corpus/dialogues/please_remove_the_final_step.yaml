name: please remove the final step
tags: [act_delete, position, face, polite]
world: office
turns:
  - "please face west"
  - "then move left 1 metre"
  - "then say ready"
  - "then face east"
  - "please remove the final step"
  - "thank you, that completes the task"
replies:
  - {turn: 5, match: 'Deleted step 4 \(face east\)'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Move(0, 1, 0, 0.5, 0.5) then 3)
  ::V(3, do Say("ready") then 4)
  ::V(4, end)
  ::nil)
