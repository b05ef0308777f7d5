name: dock run twice please
tags: [reuse, act_use_task, twice, polite]
world: office
turns:
  - "go to the charging dock"
  - "go to the hallway"
  - "save this as dock run"
  - "dock run twice please"
  - "done"
replies:
  - {turn: 4, match: 'Using your task ''dock run'''}
  - {turn: 4, match: 'Added steps 1-4'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Navigate("charging dock") then 4)
  ::V(4, do Navigate("hallway") then 5)
  ::V(5, end)
  ::nil)
tasks: [dock run]
