name: please do change the say
tags: [act_yes_no, act_correct, say]
world: office
turns:
  - "go to the barista"
  - "say coffee please"
  - "two meters"
  - "no thanks"
  - "that's all for now"
replies:
  - {turn: 3, match: '^Should I add move forward 2 m as a new step\?$'}
  - {turn: 4, match: '^OK, nothing changed\.'}
program: |
  P(V(1, do Navigate("barista") then 2),
  V(2, do Say("coffee please") then 3)
  ::V(3, end)
  ::nil)
