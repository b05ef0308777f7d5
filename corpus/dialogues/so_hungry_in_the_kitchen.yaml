name: so hungry in the kitchen
tags: [act_not_instruction, navigate, say]
world: office
turns:
  - "go to the kitchen"
  - "I'm so hungry"
  - "say lunch"
  - "that's the lot for this one"
replies:
  - {turn: 2, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 3, match: 'Added step 2: say "lunch"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Say("lunch") then 3)
  ::V(3, end)
  ::nil)
