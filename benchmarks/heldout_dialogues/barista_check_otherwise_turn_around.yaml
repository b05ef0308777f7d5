name: barista check otherwise turn around
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say hi"
  - "um turn around i guess"
  - "then go to the lab"
  - "all done"
replies:
  - {turn: 2, match: 'if I don''t see the barista'}
  - {turn: 3, match: 'Added step 4 \(if I don''t see the barista\)'}
  - {turn: 4, match: 'Added step 5'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hi") then 5)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, do Navigate("lab") then 6)
  ::V(6, end)
  ::nil)
