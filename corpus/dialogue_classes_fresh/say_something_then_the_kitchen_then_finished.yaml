# "then head to the kitchen" is a new step, not the words to say; the say still has no words when the
# teacher finishes, so the robot asks again and no program is complete.
name: say something then the kitchen then finished
tags: [pending_question_yields, hole_say, say, navigate]
world: office
turns:
  - "say something"
  - "oh and then head to the kitchen"
  - "that's all"
replies:
  - {turn: 1, match: 'What should I say\?'}
  - {turn: 2, match: 'Added step 2: go to the kitchen'}
  - {turn: 2, match: '^(?![\s\S]*say "oh)'}
  - {turn: 3, match: '(?i)what should I say'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
program: null
