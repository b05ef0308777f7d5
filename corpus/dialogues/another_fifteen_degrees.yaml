name: another fifteen degrees
tags: [noise, turn, feet_degrees, numbers]
world: office
turns:
  - "turn another fifteen degrees to your right"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: turn 15° right\.'}
program: |
  P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
