name: i love this job
tags: [act_smalltalk, navigate, photo]
world: office
turns:
  - "go to the water bottle"
  - "I love this job"
  - "take a photo"
  - "then go to the lab"
  - "ok we're done"
replies:
  - {turn: 1, match: 'Added step 1: go to the water bottle'}
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Added step 3: go to the lab'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("water bottle") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, end)
  ::nil)
