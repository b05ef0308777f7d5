name: how long then say hello asked again
tags: [pending_question_yields, hole_wait, wait, say]
world: office
turns:
  - "wait"
  - "say hello"
  - "done"
replies:
  - {turn: 1, match: 'How long should I wait\?'}
  - {turn: 2, match: 'Added step 2: say "hello"'}
  - {turn: 3, match: '(?i)how long'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
program: null
