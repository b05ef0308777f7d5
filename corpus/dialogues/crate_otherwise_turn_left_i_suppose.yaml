name: crate otherwise turn left i suppose
tags: [act_answer, if, photo, turn, navigate]
world: office
turns:
  - "if you can see the crate, take a photo of it"
  - "otherwise just turn left I suppose"
  - "then go to the door"
  - "fine, that's it"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the crate\?'}
  - {turn: 2, match: 'Added step 3 \(if I don''t see the crate\): turn 90° left'}
  - {turn: 3, match: 'Added step 4: go to the door'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Visible("crate") then 2 else 3),
  V(2, do Photo() then 4)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, do Navigate("door") then 5)
  ::V(5, end)
  ::nil)
