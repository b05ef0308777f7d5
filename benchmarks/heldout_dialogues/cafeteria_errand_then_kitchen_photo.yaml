name: cafeteria errand then kitchen photo
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "hey robot, go to the cafeteria please"
  - "oh sorry, i mean the kitchen"
  - "then drive forward 3 feet"
  - "take a picture"
  - "ok thats it"
replies:
  - {turn: 1, match: 'I don''t know a cafeteria'}
  - {turn: 2, match: 'go to the kitchen'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Added step 3'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
