name: thank you kindly much appreciated
tags: [act_smalltalk, face, photo]
world: office
turns:
  - "please face west"
  - "thank you kindly"
  - "now please take a photo"
  - "much appreciated"
  - "that will be all"
replies:
  - {turn: 1, match: 'Added step 1: face west'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
