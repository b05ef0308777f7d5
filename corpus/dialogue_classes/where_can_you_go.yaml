name: where can you go
tags: [session, places, polite]
world: office
turns:
  - "where can you go?"
  - "go to the hallway please"
  - "that's all"
replies:
  - {turn: 1, match: '(?is)^(?=.*kitchen)(?=.*lab)(?=.*office)(?=.*hallway)(?=.*storeroom)'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, end)
  ::nil)
