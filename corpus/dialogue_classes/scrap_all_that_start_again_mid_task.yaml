name: scrap all that start again mid task
tags: [reading, start_over, british]
world: office
turns:
  - "go to the office"
  - "say hi"
  - "scrap all that, start again"
  - "go to the lab"
  - "take a photo"
  - "done"
replies:
  - {turn: 3, match: 'Started (over|a new task)'}
  - {turn: 4, match: 'Added step 1: go to the lab'}
  - {turn: 5, match: 'Added step 2: take a photo'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Photo() then 3)
  ::V(3, end)
  ::nil)
tasks: []
