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
  - {turn: 1, match: 'OK\. So far: Move 1 m\. How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Got it\. So far: Move 2 m\. What should I do next\?'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
