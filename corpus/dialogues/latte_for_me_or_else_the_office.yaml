name: latte for me or else the office
tags: [act_answer, navigate, if, say]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say \"a latte for me\""
  - "if not, go to the office"
  - "ok done"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 3, match: 'Added step 4 \(if I don''t see the barista\): go to the office'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("a latte for me") then 5)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
