name: swap out the turn for a pause
tags: [act_replace, turn, wait, degrees]
world: office
turns:
  - "go to the water bottle"
  - "turn right 60 degrees"
  - "say got it"
  - "swap out the turn for a 2 second pause"
  - "that'll do, we're done"
replies:
  - {turn: 4, match: 'Replaced step 2: turn 60° right → wait 2 s'}
program: |
  P(V(1, do Navigate("water bottle") then 2),
  V(2, do Wait(2) then 3)
  ::V(3, do Say("got it") then 4)
  ::V(4, end)
  ::nil)
