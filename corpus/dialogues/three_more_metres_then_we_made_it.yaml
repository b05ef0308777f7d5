name: three more metres then we made it
tags: [act_repeat, move, say]
world: office
turns:
  - "go forward 1 metre"
  - "three more of those"
  - "then say we made it"
  - "that'll be it"
replies:
  - {turn: 2, match: 'Added steps 2-4: move forward 1 m; move forward 1 m; move forward 1 m'}
  - {turn: 3, match: 'Added step 5: say "we made it"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
  ::V(5, do Say("we made it") then 6)
  ::V(6, end)
  ::nil)
