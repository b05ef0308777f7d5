# With its body deleted the loop has nothing to repeat: the robot asks, and no program is complete.
name: deleted loop body leaves a question
tags: [session, while, delete_step, hole_step]
world: office
turns:
  - "while you're not at the charging dock, go forward one foot"
  - "delete the move"
replies:
  - {turn: 2, match: 'Deleted step'}
  - {turn: 2, match: '\?'}
program: null
