name: what is patrol
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "call this task patrol"
  - "what is patrol?"
  - "go to the kitchen"
  - "done"
replies:
  - {turn: 4, match: '''patrol'' is:'}
  - {turn: 4, match: '1\. Go to the hallway\.'}
  - {turn: 4, match: '2\. Take a photo\.'}
  - {turn: 5, match: 'Added step 1: go to the kitchen\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, end)
  ::nil)
tasks: [patrol]
