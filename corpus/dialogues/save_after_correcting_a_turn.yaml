name: save after correcting a turn
tags: [act_save, act_query_task]
world: office
turns:
  - "go to the storeroom"
  - "turn left"
  - "no, turn right"
  - "take a picture"
  - "save it as store check"
  - "what is store check?"
  - "go to the hallway"
  - "done"
replies:
  - {turn: 3, match: 'Changed step 2: turn 90° left → turn 90° right\.'}
  - {turn: 5, match: 'Saved ''store check'''}
  - {turn: 5, match: 'started a new task'}
  - {turn: 6, match: '''store check'' is:'}
  - {turn: 6, match: '2\. Turn 90° right\.'}
  - {turn: 7, match: 'Added step 1: go to the hallway\.'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, end)
  ::nil)
tasks: [store check]
