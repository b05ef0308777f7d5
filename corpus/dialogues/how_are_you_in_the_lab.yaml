name: how are you in the lab
tags: [act_smalltalk, navigate, say]
world: office
turns:
  - "go to the lab"
  - "how are you doing today?"
  - "say \"hi everyone\""
  - "great, we're done"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: say "hi everyone"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hi everyone") then 3)
  ::V(3, end)
  ::nil)
