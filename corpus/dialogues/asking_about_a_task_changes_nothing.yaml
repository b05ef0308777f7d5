name: asking about a task changes nothing
tags: [act_query_task, act_save]
world: office
turns:
  - "go to the hallway"
  - "say hi"
  - "save it as greet"
  - "go to the kitchen"
  - "turn left"
  - "what is greet?"
  - "take a photo"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''greet'''}
  - {turn: 6, match: '''greet'' is:'}
  - {turn: 6, match: '2\. Say "hi"\.'}
  - {turn: 6, match: '^(?![\s\S]*Added)'}
  - {turn: 7, match: 'Added step 3: take a photo\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: [greet]
