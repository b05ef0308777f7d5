name: barista question then turn around then otherwise
tags: [pending_question_yields, hole_else, if, visible, say, turn, polite, complete]
world: office
turns:
  - "if you see the barista say hi"
  - "turn around please"
  - "if not, say nobody is home"
  - "that's everything"
replies:
  - {turn: 1, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 2, match: 'Added step \d+: turn 180° left'}
  - {turn: 3, match: '\(if I don''t see the barista\): say "nobody is home"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, if Visible("barista") then 2 else 3),
  V(2, do Say("hi") then 4)
  ::V(3, do Say("nobody is home") then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
