# With its body deleted the loop has nothing to repeat: the robot asks, and no program is complete.
name: while not at the crate then get rid of the move
tags: [session, while, delete_step, hole_step, feet]
world: office
turns:
  - "go to the office"
  - "while you're not at the crate, go forward two feet"
  - "ok now get rid of the move"
replies:
  - {turn: 3, match: 'Deleted step'}
  - {turn: 3, match: '\?'}
program: null
