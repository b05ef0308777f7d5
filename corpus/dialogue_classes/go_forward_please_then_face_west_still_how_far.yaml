name: go forward please then face west still how far
tags: [pending_question_yields, hole_distance, move, face, polite]
world: office
turns:
  - "go forward please"
  - "oh, and after that face west"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: face west'}
  - {turn: 3, match: '(?i)how far'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
program: null
