name: a pasted get coffee program
tags: [bad_input, photo]
world: office
turns:
  - "P(V(1, do Move(5, 0, 0, 0.5, 0.5) until Stop(0.1, \"landmark[1]\") then 2), V(2, end)::nil)"
  - "take a picture"
  - "done"
replies:
  - {turn: 1, match: 'I learn tasks from what you say; `igl check` and `igl run` take programs\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
