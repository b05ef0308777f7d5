name: make the otherwise wait ten seconds
tags: [edits_change_not_add, value, if, wait]
world: office
turns:
  - "if you see the crate, say crate, otherwise wait 5 seconds"
  - "make the wait ten seconds"
  - "done"
replies:
  - {turn: 2, match: 'Changed step 3: wait 5 s → wait 10 s'}
  - {turn: 2, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Say("crate") then 4)
  ::V(3, do Wait(10) then 4)
  ::V(4, end)
  ::nil)
