# Three slips in three turns: "teh" is "the", "sya" is "say", "thats" is "that's".
name: go to teh lab and sya good morning
tags: [repair_keeps_commands, typo, say, navigate, terse]
world: office
turns:
  - "go to teh lab"
  - "sya good morning"
  - "thats it"
replies:
  - {turn: 1, match: 'Added step 1: go to the lab'}
  - {turn: 2, match: 'Added step 2: say "good morning"'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, end)
  ::nil)
