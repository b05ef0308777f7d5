name: did you see that
tags: [act_not_instruction, move, turn]
world: office
turns:
  - "go forward 1 metre"
  - "whoa, did you see that?"
  - "anyway, turn left"
  - "all finished"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
