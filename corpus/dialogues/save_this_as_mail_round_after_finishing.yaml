name: save this as mail round after finishing
tags: [act_save]
world: office
turns:
  - "go to the office"
  - "wait 3 seconds"
  - "go to the storeroom"
  - "that's everything"
  - "save this as mail round"
replies:
  - {turn: 4, match: 'Done: that is the whole task'}
  - {turn: 5, match: 'Saved ''mail round'''}
  - {turn: 5, match: 'started a new task'}
program: null
tasks: [mail round]
