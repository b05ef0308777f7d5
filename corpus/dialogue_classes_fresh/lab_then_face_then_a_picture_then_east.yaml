name: lab then face then a picture then east
tags: [pending_question_yields, hole_face, face, photo, navigate, complete]
world: office
turns:
  - "go to the lab"
  - "then face"
  - "take a picture too"
  - "east"
  - "that's it"
replies:
  - {turn: 2, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 3, match: 'Added step 3: take a photo'}
  - {turn: 4, match: 'Step 2 is now: face east'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Face(0) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
