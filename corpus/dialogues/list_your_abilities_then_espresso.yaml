name: list your abilities then espresso
tags: [act_help, navigate, say]
world: office
turns:
  - "list your abilities please"
  - "go to the coffee machine"
  - "say espresso"
  - "ok that's enough, we're done"
replies:
  - {turn: 1, match: 'I can move, turn'}
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the coffee machine'}
  - {turn: 3, match: 'Added step 2: say "espresso"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Say("espresso") then 3)
  ::V(3, end)
  ::nil)
