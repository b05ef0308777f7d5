name: describe the coffee run
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the coffee machine"
  - "say a coffee for the lab"
  - "go to the lab"
  - "call this task coffee run"
  - "describe the coffee run"
  - "ok thanks"
  - "go to the storeroom"
  - "that's everything"
replies:
  - {turn: 5, match: '''coffee run'' is:'}
  - {turn: 5, match: '2\. Say "a coffee for the lab"\.'}
  - {turn: 5, match: '3\. Go to the lab\.'}
  - {turn: 6, match: '^(?![\s\S]*Added)'}
  - {turn: 7, match: 'Added step 1: go to the storeroom\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("storeroom") then 2),
  V(2, end)
  ::nil)
tasks: [coffee run]
