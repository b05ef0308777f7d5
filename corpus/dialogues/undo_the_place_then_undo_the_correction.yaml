name: undo the place then undo the correction
tags: [act_undo, correction, several, degrees]
world: office
turns:
  - "turn left 90 degrees"
  - "no, 45 degrees"
  - "go to the charging dock"
  - "undo"
  - "undo"
  - "then go to the charging dock"
  - "that's the task"
replies:
  - {turn: 2, match: 'Changed step 1: turn 90° left → turn 45° left'}
  - {turn: 4, match: 'Undone: took out step 2 \(go to the charging dock\)'}
  - {turn: 5, match: 'Undone: changed step 1 is back to'}
  - {turn: 6, match: 'Added step 2: go to the charging dock'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Navigate("charging dock") then 3)
  ::V(3, end)
  ::nil)
