# The move is still missing its distance when the session stops, so no program is complete.
name: how far then a left turn and nothing more
tags: [pending_question_yields, hole_distance, move, turn, terse]
world: office
turns:
  - "go forward"
  - "turn left"
replies:
  - {turn: 1, match: 'How far should I move forward, or until what\?'}
  - {turn: 2, match: 'Added step 2: turn 90° left'}
program: null
