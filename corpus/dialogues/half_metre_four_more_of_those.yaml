name: half metre four more of those
tags: [act_repeat, move, wait]
world: office
turns:
  - "go forward 0.5 metres"
  - "four more of those please"
  - "then wait 1 second"
  - "yep, done"
replies:
  - {turn: 2, match: 'Added steps 2-5: move forward 0\.5 m; move forward 0\.5 m; move forward 0\.5 m; move forward 0\.5 m'}
  - {turn: 3, match: 'Added step 6: wait 1 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(0.5, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0.5, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0.5, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0.5, 0, 0, 0.5, 0.5) then 5)
  ::V(5, do Move(0.5, 0, 0, 0.5, 0.5) then 6)
  ::V(6, do Wait(1) then 7)
  ::V(7, end)
  ::nil)
