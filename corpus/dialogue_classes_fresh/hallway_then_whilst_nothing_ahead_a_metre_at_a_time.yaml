# "whilst" is "while": a loop that moves a metre at a time until something is in front.
name: hallway then whilst nothing ahead a metre at a time
tags: [reading, whilst, while, obstacle, british, move]
world: office
turns:
  - "go to the hallway"
  - "whilst there's nothing in front of you, go forward one metre"
  - "that's the lot"
replies:
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, if Obstacle(0.5) then 4 else 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 2)
  ::V(4, end)
  ::nil)
