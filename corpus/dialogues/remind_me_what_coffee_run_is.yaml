name: remind me what coffee run is
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the coffee machine"
  - "wait 30 seconds"
  - "go to the office"
  - "let's name it coffee run"
  - "go to the kitchen"
  - "remind me, what is coffee run?"
  - "that's all"
replies:
  - {turn: 4, match: 'Saved ''coffee run'''}
  - {turn: 6, match: '''coffee run'' is:'}
  - {turn: 6, match: '2\. Wait 30 s\.'}
  - {turn: 6, match: '3\. Go to the office\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, end)
  ::nil)
tasks: [coffee run]
