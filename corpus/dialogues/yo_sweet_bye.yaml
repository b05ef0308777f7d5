name: yo sweet bye
tags: [act_smalltalk, move, turn]
world: office
turns:
  - "yo"
  - "go forward 1 meter then turn right 45 degrees"
  - "sweet"
  - "that's all, bye!"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added steps 1-2: move forward 1 m; turn 45° right'}
  - {turn: 3, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
