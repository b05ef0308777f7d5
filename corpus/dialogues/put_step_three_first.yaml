name: put step three first
tags: [act_move, face, terse]
world: office
turns:
  - "go to the kitchen"
  - "say hi"
  - "face north"
  - "put step 3 first"
  - "that's it"
replies:
  - {turn: 4, match: 'Moved step 3 \(face north\) before step 1'}
program: |
  P(V(1, do Face(1.5708) then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, do Say("hi") then 4)
  ::V(4, end)
  ::nil)
