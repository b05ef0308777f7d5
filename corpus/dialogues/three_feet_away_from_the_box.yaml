name: three feet away from the box
tags: [do_until, stop_cond, feet_degrees]
world: office
turns:
  - "move forward until you're three feet away from the box"
  - "done"
replies:
  - {turn: 1, match: 'until within 0\.91 m of crate'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.9144, "crate") then 2),
  V(2, end)
  ::nil)
