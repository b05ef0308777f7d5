# "move step 3" is an edit of the plan, not a Move of the robot.
name: move step three before step one
tags: [repair_keeps_commands, act_move, photo, say, wait]
world: office
turns:
  - "say hi"
  - "wait 2 seconds"
  - "take a photo"
  - "move step 3 before step 1"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 3 \(take a photo\) before step 1'}
  - {turn: 4, match: '^(?![\s\S]*move (forward|back))'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Say("hi") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
