name: change step one to say good morning
tags: [numbering_and_replies, act_replace, say, navigate]
world: office
turns:
  - "say hello"
  - "go to the kitchen"
  - "change step 1 to say good morning"
  - "done"
replies:
  - {turn: 3, match: '(Changed|Replaced) step 1: say "hello" → say "good morning"'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Say("good morning") then 2),
  V(2, do Navigate("kitchen") then 3)
  ::V(3, end)
  ::nil)
