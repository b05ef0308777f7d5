name: barista is really nice
tags: [act_not_instruction, navigate, say]
world: office
turns:
  - "go to the barista"
  - "she's really nice by the way"
  - "say thank you"
  - "right, we're finished"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: say "thank you"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("barista") then 2),
  V(2, do Say("thank you") then 3)
  ::V(3, end)
  ::nil)
