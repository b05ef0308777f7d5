name: could you swap step two and step three
tags: [repair_keeps_commands, swap, turn, wait, say, polite]
world: office
turns:
  - "turn left"
  - "wait 2 seconds"
  - "say ready"
  - "could you swap step two and step three"
  - "that's it"
replies:
  - {turn: 4, match: '^(?![\s\S]*Added)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, do Say("ready") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
