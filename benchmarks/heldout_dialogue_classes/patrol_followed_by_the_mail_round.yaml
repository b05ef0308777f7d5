name: patrol followed by the mail round
tags: [reuse, act_use_task, two_tasks, polite]
world: office
turns:
  - "go to the hallway"
  - "go to the office"
  - "save this as patrol"
  - "go to the storeroom"
  - "say post"
  - "save this as mail round"
  - "run patrol followed by the mail round please"
  - "that's it"
replies:
  - {turn: 7, match: 'Using your task ''patrol'''}
  - {turn: 7, match: 'Using your task ''mail round'''}
  - {turn: 7, match: 'Added steps 1-4'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("hallway") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Navigate("storeroom") then 4)
  ::V(4, do Say("post") then 5)
  ::V(5, end)
  ::nil)
tasks: [patrol, mail round]
