name: delete and backspace
tags: [bad_input, photo]
world: office
turns:
  - "\x7f\x08\x08"
  - "take a picture"
  - "done"
replies:
  - {turn: 1, match: 'That is not an instruction I can follow\. I can move, turn, face a direction, go to a place, say something, take a picture and wait\.'}
program: |
  P(V(1, do Photo() then 2),
  V(2, end)
  ::nil)
