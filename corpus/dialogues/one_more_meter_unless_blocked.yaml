name: one more meter unless blocked
tags: [if, obstacle, end, move]
world: office
turns:
  - "go forward one meter. if there's something in front of you, that's it. otherwise go forward another meter."
  - "done"
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, if Obstacle(0.5) then 3 else 4)
  ::V(3, end)
  ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
