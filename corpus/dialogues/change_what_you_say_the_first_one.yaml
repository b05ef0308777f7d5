name: change what you say the first one
tags: [act_ask, act_replace, say]
world: office
turns:
  - "say hello"
  - "go to the office"
  - "say welcome"
  - "change what you say to goodbye"
  - "the first one"
  - "done"
replies:
  - {turn: 4, match: 'Do you mean step 1 \(say "hello"\) or step 3 \(say "welcome"\)\?'}
  - {turn: 5, match: '(Replaced|Changed) step 1: say "hello" → say "goodbye"'}
program: |
  P(V(1, do Say("goodbye") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Say("welcome") then 4)
  ::V(4, end)
  ::nil)
