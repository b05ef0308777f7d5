name: which way to face answered west
tags: [act_answer, navigate, face, photo]
world: office
turns:
  - "go to the office"
  - "now face"
  - "west I think"
  - "take a pic"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: go to the office'}
  - {turn: 2, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 3, match: 'Step 2 is now: face west'}
  - {turn: 4, match: 'Added step 3: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Face(3.1416) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
