name: how far until you see the crate
tags: [hole_distance, move, do_until, visible]
world: office
turns:
  - "move forward"
  - "until you see the crate"
  - "done"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Step 1 is now: move forward until I see the crate\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, end)
  ::nil)
