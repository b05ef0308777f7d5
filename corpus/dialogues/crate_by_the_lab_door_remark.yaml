name: crate by the lab door remark
tags: [act_not_instruction, navigate, photo]
world: office
turns:
  - "go to the lab"
  - "there's a crate by the lab door"
  - "take a photo"
  - "finished, thanks robot"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: take a photo'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
