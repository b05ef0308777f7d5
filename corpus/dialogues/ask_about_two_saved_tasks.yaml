name: ask about two saved tasks
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the red cone"
  - "take a photo"
  - "save this as red run"
  - "go to the blue cone"
  - "say blue"
  - "save this as blue run"
  - "what does red run do?"
  - "and what is blue run?"
  - "go to the door"
  - "that's it"
replies:
  - {turn: 7, match: '''red run'' is:'}
  - {turn: 7, match: '1\. Go to the red cone\.'}
  - {turn: 7, match: '2\. Take a photo\.'}
  - {turn: 8, match: '''blue run'' is:'}
  - {turn: 8, match: '2\. Say "blue"\.'}
  - {turn: 9, match: 'Added step 1: go to the door\.'}
  - {turn: 10, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("door") then 2),
  V(2, end)
  ::nil)
tasks: [red run, blue run]
