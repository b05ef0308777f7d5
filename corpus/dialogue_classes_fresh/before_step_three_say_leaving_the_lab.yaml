name: before step three say leaving the lab
tags: [numbering_and_replies, act_insert, act_readback, say]
world: office
turns:
  - "go to the lab"
  - "take a photo"
  - "go to the office"
  - "before step 3, say leaving the lab"
  - "what's the plan so far?"
replies:
  - {turn: 4, match: 'Inserted before step 3: say "leaving the lab"'}
  - {turn: 5, match: '(?<!\d)3\. Say "leaving the lab"\.'}
  - {turn: 5, match: '(?<!\d)4\. Go to the office\.'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Say("leaving the lab") then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
