name: step two should be a wait
tags: [act_replace, wait, say, terse]
world: office
turns:
  - "face south"
  - "say hi"
  - "move forward 1 m"
  - "step 2 should be wait 5 seconds"
  - "done"
replies:
  - {turn: 4, match: 'Replaced step 2: say "hi" → wait 5 s'}
program: |
  P(V(1, do Face(-1.5708) then 2),
  V(2, do Wait(5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
