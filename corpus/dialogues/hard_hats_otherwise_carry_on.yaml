name: hard hats otherwise carry on
tags: [act_answer, act_instruction, navigate, if, photo]
world: office
turns:
  - "go to the hallway"
  - "if you see the hard hats, take a picture"
  - "carry on as normal"
  - "then go to the storeroom"
  - "that's it"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the hard hats\?'}
  - {turn: 3, match: 'if I don''t see the hard hats, I''ll just go on'}
  - {turn: 4, match: 'Added step 4: go to the storeroom'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, if Visible("hard hats") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("storeroom") then 5)
  ::V(5, end)
  ::nil)
