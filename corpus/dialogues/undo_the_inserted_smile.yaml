name: undo the inserted smile
tags: [act_undo, act_insert, say, feet]
world: office
turns:
  - "go forward 4 feet"
  - "take a photo"
  - "before the photo say smile"
  - "undo"
  - "that's it"
replies:
  - {turn: 3, match: 'Inserted before step 2: say "smile"'}
  - {turn: 4, match: 'Undone: took out step 2'}
program: |
  P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
