name: um do the feet two more times
tags: [act_repeat, face, move]
world: office
turns:
  - "um, face east"
  - "then like go forward 2 feet"
  - "uh, do that 2 more times"
  - "yeah that's it"
replies:
  - {turn: 1, match: 'Added step 1: face east'}
  - {turn: 2, match: 'Added step 2: move forward 0\.61 m'}
  - {turn: 3, match: 'Added steps 3-4: move forward 0\.61 m.*; move forward 0\.61 m'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Face(0) then 2),
  V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Move(0.6096, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Move(0.6096, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
