name: jump back to step two
tags: [reading, goto, loop]
world: office
turns:
  - "say hello"
  - "wait two seconds"
  - "take a photo"
  - "then jump back to step 2"
replies:
  - {turn: 4, match: 'go back to step 2'}
program: |
  P(V(1, do Say("hello") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, goto 2)
  ::nil)
