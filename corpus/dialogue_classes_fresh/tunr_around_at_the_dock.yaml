# "tunr" is a turn; it must not become "run" (a run of the task).
name: tunr around at the dock
tags: [repair_keeps_commands, typo, turn, navigate]
world: office
turns:
  - "go to the charging dock"
  - "tunr around"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: turn 180° left \(turn around\)'}
  - {turn: 2, match: '^(?![\s\S]*(terminated|I can.t run))'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
