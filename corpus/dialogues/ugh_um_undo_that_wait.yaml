name: ugh um undo that wait
tags: [act_undo, fillers, wait, degrees]
world: office
turns:
  - "drive forward 1 meter"
  - "um, turn right 45 degrees"
  - "uh, and wait 2 seconds"
  - "ugh, um, undo that"
  - "um, take a picture"
  - "yeah, that's it"
replies:
  - {turn: 4, match: 'Undone: took out step 3 \(wait 2 s\)'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, -0.7854, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
