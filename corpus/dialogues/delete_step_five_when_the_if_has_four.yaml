name: delete step five when the if has four
tags: [act_ask, act_delete, past_end, if]
world: office
turns:
  - "if you see the crate, say crate, otherwise turn left"
  - "take a photo"
  - "delete step 5"
  - "ok then delete step 4"
  - "that's it"
replies:
  - {turn: 3, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:no step 5|there is no|there.?s no|only (have |has )?4 steps|there are only|does not exist|doesn.?t exist|can.?t find|cannot find|not a step|only goes up to)'}
  - {turn: 4, match: 'Deleted step 4 \(take a photo\)'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Say("crate") then 4)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
