# "then go to the lab" is a step after the if, not what to do when the barista is missing;
# finishing with the otherwise still open means nothing otherwise.
name: barista question then the lab as a new step
tags: [pending_question_yields, hole_else, if, visible, navigate]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say hi"
  - "then go to the lab"
  - "done"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 3, match: 'Added step \d+: go to the lab'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hi") then 4)
  ::V(4, do Navigate("lab") then 5)
  ::V(5, end)
  ::nil)
