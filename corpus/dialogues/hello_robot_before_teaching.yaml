name: hello robot before teaching
tags: [act_smalltalk, move, turn]
world: office
turns:
  - "hello robot"
  - "go forward 2 metres"
  - "turn left"
  - "that is it"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: move forward 2 m'}
  - {turn: 3, match: 'Added step 2: turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
