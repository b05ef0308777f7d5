# "mvoe step 1" is the edit "move", not a move of the robot.
name: mvoe step one to the end
tags: [repair_keeps_commands, typo, act_move, photo, turn, say]
world: office
turns:
  - "take a photo"
  - "turn right"
  - "say cheese"
  - "mvoe step 1 to the end"
  - "done"
replies:
  - {turn: 4, match: 'Moved step 1 \(take a photo\)'}
  - {turn: 4, match: '^(?![\s\S]*(Added|move (forward|back)))'}
program: |
  P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
  V(2, do Say("cheese") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
