name: what is in lab sweep
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the lab"
  - "drive forward until you see the crate"
  - "take a photo"
  - "remember this as lab sweep"
  - "what's in lab sweep?"
  - "go to the hallway"
  - "done"
replies:
  - {turn: 5, match: '''lab sweep'' is:'}
  - {turn: 5, match: '1\. Go to the lab\.'}
  - {turn: 5, match: '2\. Move forward until I see the crate\.'}
  - {turn: 6, match: 'Added step 1: go to the hallway\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, end)
  ::nil)
tasks: [lab sweep]
