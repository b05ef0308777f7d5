name: remove the forward move from the loop
tags: [session, while, delete_step, hole_step, british]
world: office
turns:
  - "go to the hallway"
  - "while there's nothing in front of you, go forward half a metre"
  - "remove the forward move"
replies:
  - {turn: 3, match: 'Deleted step'}
  - {turn: 3, match: '\?'}
program: null
