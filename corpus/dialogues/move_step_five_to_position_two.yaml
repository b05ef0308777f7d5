name: move step five to position two
tags: [act_move, say, navigate]
world: office
turns:
  - "go to the lab"
  - "go to the office"
  - "go to the kitchen"
  - "go to the hallway"
  - "say tour over"
  - "move step 5 to position 2"
  - "ok that's it"
replies:
  - {turn: 6, match: 'Moved step 5 \(say "tour over"\) before step 2'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("tour over") then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, do Navigate("kitchen") then 5)
  ::V(5, do Navigate("hallway") then 6)
  ::V(6, end)
  ::nil)
