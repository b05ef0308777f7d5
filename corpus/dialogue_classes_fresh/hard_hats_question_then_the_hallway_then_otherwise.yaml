# "after that, head to the hallway" is a step after the if, not what to do without the hard hats;
# the otherwise, given a turn later, still fills the open branch.
name: hard hats question then the hallway then otherwise
tags: [pending_question_yields, hole_else, if, visible, photo, navigate, complete]
world: office
turns:
  - "go to the lab"
  - "if you can see the hard hats, take a picture"
  - "and after that, head to the hallway"
  - "otherwise say no hats"
  - "done"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the hard hats\?'}
  - {turn: 3, match: 'Added step \d+: go to the hallway'}
  - {turn: 4, match: '\(if I don''t see the hard hats\): say "no hats"'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, if Visible("hard hats") then 3 else 4)
  ::V(3, do Photo() then 5)
  ::V(4, do Say("no hats") then 5)
  ::V(5, do Navigate("hallway") then 6)
  ::V(6, end)
  ::nil)
