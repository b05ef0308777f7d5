name: coffee machine broken again
tags: [act_not_instruction, navigate, say]
world: office
turns:
  - "go to the coffee machine"
  - "ugh, the coffee machine is broken again"
  - "say out of order"
  - "then go to the office"
  - "that's all of it"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: say "out of order"'}
  - {turn: 4, match: 'Added step 3: go to the office'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Say("out of order") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, end)
  ::nil)
