name: name this task morning rounds
tags: [act_save]
world: office
turns:
  - "go to the kitchen"
  - "say good morning"
  - "go to the lab"
  - "say good morning"
  - "name this task morning rounds"
replies:
  - {turn: 4, match: 'Added step 4: say "good morning"\.'}
  - {turn: 5, match: 'Saved ''morning rounds'''}
  - {turn: 5, match: 'started a new task'}
program: null
tasks: [morning rounds]
