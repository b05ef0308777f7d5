# "trun" is a turn; it must not become "run".
name: trun left is not run
tags: [repair_keeps_commands, typo, turn, navigate]
world: office
turns:
  - "go to the kitchen"
  - "trun left"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: turn 90° left'}
  - {turn: 2, match: '^(?![\s\S]*(terminated|I can.t run))'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
