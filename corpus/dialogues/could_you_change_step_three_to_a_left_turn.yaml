name: could you change step three to a left turn
tags: [act_replace, turn, polite, feet]
world: office
turns:
  - "Please go forward 4 feet."
  - "Next, please take a photo."
  - "Then please turn right."
  - "Could you change step 3 to a left turn instead, please?"
  - "Thanks, that's the whole task."
replies:
  - {turn: 4, match: '(Replaced|Changed) step 3: turn 90° right → turn 90° left'}
program: |
  P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
