name: make the turn smaller the right one
tags: [act_ask, act_replace, turn, degrees]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "turn right"
  - "wait 2 seconds"
  - "make the turn 45 degrees"
  - "the right one"
  - "finished"
replies:
  - {turn: 5, match: 'Do you mean step 1 \(turn 90° left\) or step 3 \(turn 90° right\)\?'}
  - {turn: 6, match: '(Replaced|Changed) step 3: turn 90° right → turn 45° right'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -0.7854, 0.5, 0.5) then 4)
  ::V(4, do Wait(2) then 5)
  ::V(5, end)
  ::nil)
