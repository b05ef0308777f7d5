name: three undos in a row
tags: [act_undo, several]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "turn around"
  - "say bye"
  - "undo"
  - "undo"
  - "undo that too"
  - "then go to the office"
  - "that's it"
replies:
  - {turn: 5, match: 'Undone: took out step 4 \(say "bye"\)'}
  - {turn: 6, match: 'Undone: took out step 3 \(turn 180° left'}
  - {turn: 7, match: 'Undone: took out step 2 \(take a photo\)'}
  - {turn: 8, match: 'Added step 2: go to the office'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, end)
  ::nil)
