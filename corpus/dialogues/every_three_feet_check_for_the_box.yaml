name: every three feet check for the box
tags: [do_until, visible, feet_degrees]
world: office
turns:
  - "every three feet check for the box"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I see the crate\.'}
program: |
  P(V(1, do Move(0.9144, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, end)
  ::nil)
