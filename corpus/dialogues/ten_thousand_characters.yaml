name: ten thousand characters
tags: [bad_input, turn]
world: office
turns:
  - >-
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      please please please please please please please please please please please please please please
      okay
  - "turn left"
  - "done"
replies:
  - {turn: 1, match: 'That is 10000 characters, too long for me to follow as one turn\.'}
program: |
  P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
  V(2, end)
  ::nil)
