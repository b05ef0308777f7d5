name: finish while asked how long
tags: [act_finish]
world: office
turns:
  - "take a picture"
  - "wait"
  - "that's everything"
  - "5 seconds"
  - "that's everything"
replies:
  - {turn: 2, match: 'How long should I wait'}
  - {turn: 3, match: '(?i)how long'}
  - {turn: 3, match: '^(?![\s\S]*Done: that is the whole task)'}
  - {turn: 4, match: 'Step 2 is now: wait 5 s\.'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Photo() then 2),
  V(2, do Wait(5) then 3)
  ::V(3, end)
  ::nil)
tasks: []
