name: besides moving what can you do
tags: [act_help, act_repeat, move, photo]
world: office
turns:
  - "go forward 1 metre"
  - "and again"
  - "what can you do besides moving?"
  - "then take a picture"
  - "ok finished"
replies:
  - {turn: 2, match: 'Added step 2: move forward 1 m'}
  - {turn: 3, match: 'I can move'}
  - {turn: 4, match: 'Added step 3: take a photo'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
