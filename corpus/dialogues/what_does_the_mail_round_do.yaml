name: what does the mail round do
tags: [act_query_task, act_save, act_use_task]
world: office
turns:
  - "go to the office"
  - "say mail is here"
  - "go to the lab"
  - "say mail is here"
  - "save this as mail round"
  - "what does the mail round do"
  - "ok, do the mail round"
  - "that's everything"
replies:
  - {turn: 6, match: '''mail round'' is:'}
  - {turn: 6, match: '1\. Go to the office\.'}
  - {turn: 6, match: '4\. Say "mail is here"\.'}
  - {turn: 6, match: '^(?![\s\S]*Added)'}
  - {turn: 7, match: 'Using your task ''mail round'''}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("mail is here") then 3)
  ::V(3, do Navigate("lab") then 4)
  ::V(4, do Say("mail is here") then 5)
  ::V(5, end)
  ::nil)
tasks: [mail round]
