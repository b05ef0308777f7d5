name: which turn neither
tags: [act_yes_no, act_ask, act_delete]
world: office
turns:
  - "turn left"
  - "take a picture"
  - "turn right"
  - "get rid of the turn"
  - "neither, leave them"
  - "finished"
replies:
  - {turn: 4, match: '^Do you mean step 1 \(turn 90° left\) or step 3 \(turn 90° right\)\?$'}
  - {turn: 5, match: '^OK, nothing changed\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
