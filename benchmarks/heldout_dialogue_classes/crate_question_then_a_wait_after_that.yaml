name: crate question then a wait after that
tags: [pending_question_yields, hole_else, if, visible, wait]
world: office
turns:
  - "if you see the crate say crate"
  - "after that, wait 3 seconds"
  - "finished"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the crate\?'}
  - {turn: 2, match: 'Added step \d+: wait 3 s'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Say("crate") then 3)
  ::V(3, do Wait(3) then 4)
  ::V(4, end)
  ::nil)
