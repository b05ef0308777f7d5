name: red cone photo otherwise nothing
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "drive to the hallway"
  - "if you see the red cone take a photo"
  - "nothing"
  - "then head back to the charging dock"
  - "thats it thanks"
replies:
  - {turn: 2, match: 'if I don''t see the red cone'}
  - {turn: 3, match: 'just go on'}
  - {turn: 4, match: 'Added step 4'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, if Visible("red cone") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("charging dock") then 5)
  ::V(5, end)
  ::nil)
