name: say good morning and wait
tags: [do, say, wait]
world: office
turns:
  - "say good morning everyone"
  - "wait two minutes"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: say "good morning everyone"\.'}
  - {turn: 2, match: 'Added step 2: wait 120 s\.'}
program: |
  P(V(1, do Say("good morning everyone") then 2),
  V(2, do Wait(120) then 3)
  ::V(3, end)
  ::nil)
