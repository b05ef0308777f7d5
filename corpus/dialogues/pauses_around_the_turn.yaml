name: pauses around the turn
tags: [noise, turn, feet_degrees]
world: office
turns:
  - "to your left <pause> turn <pause> twenty degrees"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 20° left\.'}
program: |
  P(V(1, do Move(0, 0, 0.3491, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
