name: doing great on the way to the storeroom
tags: [act_smalltalk, loop, photo]
world: office
turns:
  - "drive forward until you reach the storeroom"
  - "you're doing great"
  - "take a photo"
  - "ok, done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 0\.5 m of the storeroom'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
