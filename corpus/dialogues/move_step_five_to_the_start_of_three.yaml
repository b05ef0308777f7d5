name: move step five to the start of three
tags: [act_ask, act_move, past_end, say]
world: office
turns:
  - "go to the lab"
  - "take a picture"
  - "say cheese"
  - "move step 5 to the start"
  - "never mind, move step 3 to the start"
  - "that's everything"
replies:
  - {turn: 4, match: '^(?![\s\S]*(Deleted|Replaced|Inserted|Moved|Changed|Added))[\s\S]*(?i:no step 5|there is no|there.?s no|only (have |has )?3 steps|there are only|does not exist|doesn.?t exist|can.?t find|cannot find|not a step|only goes up to)'}
  - {turn: 5, match: 'Moved step 3 \(say "cheese"\) before step 1'}
program: |
  P(V(1, do Say("cheese") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
