name: what is patrol then use it
tags: [reuse, act_use_task, act_query_task]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "save this as patrol"
  - "what is patrol?"
  - "go to the lab"
  - "then patrol"
  - "done"
replies:
  - {turn: 4, match: '''patrol'' is:'}
  - {turn: 4, match: '(?i)(?<!\d)2\. take a photo'}
  - {turn: 6, match: 'Using your task ''patrol'''}
  - {turn: 6, match: 'Added steps 2-3'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Navigate("hallway") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: [patrol]
