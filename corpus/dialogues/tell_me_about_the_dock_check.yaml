name: tell me about the dock check
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the charging dock"
  - "face east"
  - "call it dock check"
  - "tell me about the dock check"
  - "wait 1 second"
  - "that's everything"
replies:
  - {turn: 4, match: '''dock check'' is:'}
  - {turn: 4, match: '1\. Go to the charging dock\.'}
  - {turn: 4, match: '2\. Face east\.'}
  - {turn: 5, match: 'Added step 1: wait 1 s\.'}
  - {turn: 6, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Wait(1) then 2),
  V(2, end)
  ::nil)
tasks: [dock check]
