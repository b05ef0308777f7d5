name: scrap the turn terse
tags: [act_delete, turn, degrees, terse]
world: office
turns:
  - "forward 2 m"
  - "turn right 30 degrees"
  - "snap a pic"
  - "wait 1 second"
  - "scrap the turn"
  - "that's it"
replies:
  - {turn: 5, match: 'Deleted step 2 \(turn 30° right\)'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Wait(1) then 4)
  ::V(4, end)
  ::nil)
