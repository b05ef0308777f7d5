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
  - {turn: 3, match: 'Undone: changed step 1 is back to: move forward — how far\? \(instead of: move forward 2 m\)'}
  - {turn: 4, match: 'Step 1 is now: move forward 3 m\.'}
program: |
  P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
