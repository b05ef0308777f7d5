name: restart twice in a row
tags: [act_restart]
world: office
turns:
  - "go to the door"
  - "restart"
  - "go to the crate"
  - "take a photo"
  - "start over please"
  - "go to the water bottle"
  - "done"
replies:
  - {turn: 2, match: 'Started (over|a new task)'}
  - {turn: 3, match: 'Added step 1: go to the crate\.'}
  - {turn: 5, match: 'Started (over|a new task)'}
  - {turn: 6, match: 'Added step 1: go to the water bottle\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("water bottle") then 2),
  V(2, end)
  ::nil)
tasks: []
