name: what are your skills at the kitchen door
tags: [act_help, navigate, turn]
world: office
turns:
  - "go to the kitchen door"
  - "what are your skills?"
  - "then turn around"
  - "done and done"
replies:
  - {turn: 2, match: 'I can move'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: turn 180° left \(turn around\)'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen door") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
