# "swop" is the British spelling of "swap": the edit, not "stop" and not a new step.
name: could you swop steps two and three
tags: [repair_keeps_commands, swap, british, polite, say, wait]
world: office
turns:
  - "go to the office"
  - "say hello"
  - "wait 4 seconds"
  - "could you swop steps 2 and 3 please"
  - "ta, that's it"
replies:
  - {turn: 4, match: '^(?![\s\S]*Added)'}
  - {turn: 4, match: '(?i)step 2[\s\S]*step 3|step 3[\s\S]*step 2'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Wait(4) then 3)
  ::V(3, do Say("hello") then 4)
  ::V(4, end)
  ::nil)
