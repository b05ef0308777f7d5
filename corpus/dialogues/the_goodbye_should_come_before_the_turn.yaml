name: the goodbye should come before the turn
tags: [act_move, say, turn]
world: office
turns:
  - "go to the office"
  - "turn left"
  - "say goodbye"
  - "the goodbye should come before the turn"
  - "ok we're done"
replies:
  - {turn: 4, match: 'Moved step 3 \(say "goodbye"\) before step 2'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("goodbye") then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
