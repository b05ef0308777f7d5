# The issue's second session: the distance is asked for and given as the next turn.
name: how far two meters then left
tags: [hole_distance, move, turn, do]
world: office
turns:
  - "move forward"
  - "two meters"
  - "then turn left"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward — how far\?'}
  - {turn: 2, match: 'Step 1 is now: move forward 2 m\.'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
