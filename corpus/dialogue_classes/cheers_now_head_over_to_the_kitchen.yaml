name: cheers now head over to the kitchen
tags: [reading, british, navigate, polite]
world: office
turns:
  - "turn around"
  - "cheers, now head over to the kitchen"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: go to the kitchen'}
program: |
  P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, end)
  ::nil)
