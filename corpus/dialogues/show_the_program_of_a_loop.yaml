name: show the program of a loop
tags: [show_program, while, visible, wait]
world: office
turns:
  - "while you see the barista wait five seconds"
  - "show me the program"
replies:
  - {turn: 2, match: '^P\(V\(1, if Visible\("barista"\) then 2 else 3\),\nV\(2, do Wait\(5\) then 1\)\n::V\(3, end\)\n::nil\)'}
program: |
  P(V(1, if Visible("barista") then 2 else 3),
  V(2, do Wait(5) then 1)
  ::V(3, end)
  ::nil)
