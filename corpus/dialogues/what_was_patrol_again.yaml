name: what was patrol again
tags: [act_query_task, act_save, act_use_task]
world: office
turns:
  - "go to the lab door"
  - "go to the office door"
  - "go to the kitchen door"
  - "call this task patrol"
  - "sorry, what was patrol again?"
  - "ok, patrol please"
  - "that's all, thanks"
replies:
  - {turn: 5, match: '''patrol'' is:'}
  - {turn: 5, match: '3\. Go to the kitchen door\.'}
  - {turn: 5, match: '^(?![\s\S]*Added)'}
  - {turn: 6, match: 'Using your task ''patrol'''}
  - {turn: 6, match: 'Added steps 1-3'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab door") then 2),
  V(2, do Navigate("office door") then 3)
  ::V(3, do Navigate("kitchen door") then 4)
  ::V(4, end)
  ::nil)
tasks: [patrol]
