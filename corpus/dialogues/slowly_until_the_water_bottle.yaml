name: slowly until the water bottle
tags: [do_until, visible, move]
world: office
turns:
  - "go forward slowly until you see the water bottle"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I see the water bottle\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.2, 0.2) until Visible("water bottle") then 2),
  V(2, end)
  ::nil)
