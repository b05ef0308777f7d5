name: coffee machine on then the office
tags: [pending_question_yields, hole_else, if, asked, photo, navigate]
world: office
turns:
  - "go to the kitchen"
  - "if the coffee machine is on, take a photo"
  - "next, go to the office"
  - "that's all"
replies:
  - {turn: 3, match: 'Added step \d+: go to the office'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Asked("is the coffee machine on?") then 3 else 4)
  ::V(3, do Photo() then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
