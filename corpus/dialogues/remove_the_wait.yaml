name: remove the wait
tags: [delete_step, wait, say]
world: office
turns:
  - "say hi"
  - "wait ten seconds"
  - "say bye"
  - "remove the wait"
  - "done"
replies:
  - {turn: 4, match: 'Deleted step 2 \(wait 10 s\)\.'}
program: |
  P(V(1, do Say("hi") then 2),
  V(2, do Say("bye") then 3)
  ::V(3, end)
  ::nil)
