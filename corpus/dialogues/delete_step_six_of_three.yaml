name: delete step six of three
tags: [act_ask, act_delete, past_end]
world: office
turns:
  - "go forward 1 metre"
  - "turn right"
  - "take a photo"
  - "delete step 6"
  - "ok, delete step 2 then"
  - "done"
replies:
  - {turn: 4, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:no step 6|there is no|there.?s no|only (have |has )?3 steps|there are only|does not exist|doesn.?t exist|can.?t find|cannot find|not a step|only goes up to)'}
  - {turn: 5, match: 'Deleted step 2 \(turn 90° right\)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
