name: nice one and awesome
tags: [act_smalltalk, turn, move]
world: office
turns:
  - "turn right 90 degrees"
  - "nice one"
  - "now go forward 5 feet"
  - "awesome"
  - "that's all for today"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: move forward 1\.52 m'}
  - {turn: 4, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Move(1.524, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
