# The leading "right" is a discourse word, not a direction.
name: right so go forward two metres
tags: [reading, discourse_word, british, move]
world: office
turns:
  - "right, so go forward two metres"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward 2 m'}
  - {turn: 1, match: '^(?![\s\S]*turn)'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
