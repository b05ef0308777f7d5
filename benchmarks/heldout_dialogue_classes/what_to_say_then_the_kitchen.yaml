name: what to say then the kitchen
tags: [pending_question_yields, hole_say, say, navigate, polite]
world: office
turns:
  - "say something"
  - "go to the kitchen please"
  - "ok that's it"
replies:
  - {turn: 1, match: 'What should I say\?'}
  - {turn: 2, match: 'Added step 2: go to the kitchen'}
  - {turn: 3, match: '(?i)what should I say'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
program: null
