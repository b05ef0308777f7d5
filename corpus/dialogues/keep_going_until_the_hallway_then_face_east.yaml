name: keep going until the hallway then face east
tags: [act_instruction, loop, face, photo]
world: office
turns:
  - "please keep going forward until you reach the hallway"
  - "then face east and snap a pic"
  - "cheers, that's the task"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 0\.5 m of the hallway'}
  - {turn: 2, match: 'Added steps 2-3: face east; take a photo'}
  - {turn: 3, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "hallway") then 2),
  V(2, do Face(0) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
