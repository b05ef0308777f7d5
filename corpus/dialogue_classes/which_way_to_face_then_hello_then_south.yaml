name: which way to face then hello then south
tags: [pending_question_yields, hole_face, face, say, complete]
world: office
turns:
  - "face"
  - "say hello"
  - "south"
  - "done"
replies:
  - {turn: 1, match: 'Which way should I face: north, south, east or west\?'}
  - {turn: 2, match: 'Added step 2: say "hello"'}
  - {turn: 3, match: 'Step 1 is now: face south'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Say("hello") then 3)
  ::V(3, end)
  ::nil)
