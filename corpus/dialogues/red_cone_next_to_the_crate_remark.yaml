name: red cone next to the crate remark
tags: [act_not_instruction, navigate, photo]
world: office
turns:
  - "go to the storeroom"
  - "the red cone is next to the crate in there"
  - "take a picture"
  - "okay that's the task finished"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
