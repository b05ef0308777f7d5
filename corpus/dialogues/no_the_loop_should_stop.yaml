name: no the loop should stop
tags: [act_yes_no, act_delete, goto, warning]
world: office
turns:
  - "say hello, wait two seconds, then go back to the start"
  - "we're done"
  - "no, not forever"
  - "delete step 3"
  - "we're done"
replies:
  - {turn: 2, match: 'repeats forever unless you tell me to stop — is that what you want\?$'}
  - {turn: 3, match: '^OK, nothing changed\.'}
  - {turn: 4, match: '^Deleted step 3 \(go back to step 1\)\.'}
  - {turn: 5, match: '^Done: that is the whole task \(2 steps\)\.'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, end)
  ::nil)
