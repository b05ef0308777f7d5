name: good morning the lab and say it again
tags: [reading, repeat, say, pronoun]
world: office
turns:
  - "say good morning"
  - "go to the lab"
  - "say it again"
  - "done"
replies:
  - {turn: 3, match: 'Added step 3: say "good morning"'}
program: |
  P(V(1, do Say("good morning") then 2),
  V(2, do Navigate("lab") then 3)
  ::V(3, do Say("good morning") then 4)
  ::V(4, end)
  ::nil)
