name: let me think then turn around
tags: [act_not_instruction, navigate, turn]
world: office
turns:
  - "go to the lab"
  - "hmm, let me think"
  - "ok, turn around"
  - "nothing else to add, finished"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: turn 180° left \(turn around\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
