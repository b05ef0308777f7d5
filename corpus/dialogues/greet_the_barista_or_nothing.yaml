name: greet the barista or nothing
tags: [act_answer, move, if, say, turn]
world: office
turns:
  - "drive forward 2 meters"
  - "if you see the barista say hi"
  - "nah, nothing"
  - "turn around"
  - "we're done"
replies:
  - {turn: 2, match: 'What should I do if I don''t see the barista\?'}
  - {turn: 3, match: 'if I don''t see the barista, I''ll just go on'}
  - {turn: 4, match: 'Added step 4: turn 180° left \(turn around\)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hi") then 4)
  ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
