name: move step three to the start names it
tags: [numbering_and_replies, act_move, face]
world: office
turns:
  - "go to the lab"
  - "say hi"
  - "face west"
  - "move step 3 to the start"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 3 \(face west\)'}
program: |
  P(V(1, do Face(3.1416) then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Say("hi") then 4)
  ::V(4, end)
  ::nil)
