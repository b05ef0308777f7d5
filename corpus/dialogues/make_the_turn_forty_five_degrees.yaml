name: make the turn forty five degrees
tags: [act_replace, turn, degrees]
world: office
turns:
  - "go to the hallway"
  - "turn left"
  - "take a picture"
  - "say all clear"
  - "make the turn 45 degrees"
  - "that's everything"
replies:
  - {turn: 5, match: '(Replaced|Changed) step 2: turn 90° left → turn 45° left'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Move(0, 0, 0.7854, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Say("all clear") then 5)
  ::V(5, end)
  ::nil)
