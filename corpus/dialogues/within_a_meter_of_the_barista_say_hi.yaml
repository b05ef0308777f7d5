name: within a meter of the barista say hi
tags: [if, stop_cond, say, hole_else]
world: office
turns:
  - "if you are within a meter of the barista say hi"
  - "nothing"
  - "done"
replies:
  - {turn: 2, match: 'All right: if I am not within 1 m of the barista, I''ll just go on\.'}
program: |
  P(V(1, if Stop(1, "barista") then 2 else 3),
  V(2, do Say("hi") then 3)
  ::V(3, end)
  ::nil)
