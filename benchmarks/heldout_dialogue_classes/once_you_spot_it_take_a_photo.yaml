name: once you spot it take a photo
tags: [reading, do_until, visible, photo, pronoun]
world: office
turns:
  - "drive forward until you see the crate. once you spot it, take a photo"
  - "done"
replies:
  - {turn: 1, match: 'move forward until I see the crate'}
  - {turn: 1, match: 'take a photo'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
