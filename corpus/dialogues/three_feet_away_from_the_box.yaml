name: three feet away from the box
tags: [do_until, stop_cond, feet_degrees]
world: office
turns:
  - "move forward until you're three feet away from the box"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 0\.91 m of the crate\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.9144, "crate") then 2),
  V(2, end)
  ::nil)
