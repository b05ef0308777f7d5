name: haha then do that again
tags: [act_smalltalk, act_repeat, turn]
world: office
turns:
  - "turn left 30 degrees"
  - "haha you're cute"
  - "do that again"
  - "finished now"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: turn 30° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 0.5236, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 0.5236, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
