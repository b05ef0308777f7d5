name: undo an answer
tags: [undo, hole_distance, move]
world: office
turns:
  - "move forward"
  - "two meters"
  - "undo"
  - "three meters"
  - "done"
replies:
  - {turn: 3, match: 'Undone\. So far: Move 1 m\. How far should I move forward, or until what\?'}
  - {turn: 4, match: 'Move 3 m'}
program: |
  P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
