# Two saved tasks in one sentence, joined by "followed by".
name: coffee check followed by office hello
tags: [reuse, act_use_task, two_tasks, polite]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "save this as coffee check"
  - "go to the office"
  - "say hello everyone"
  - "save that as office hello"
  - "coffee check followed by office hello, please"
  - "that's all"
replies:
  - {turn: 3, match: 'Saved ''coffee check'''}
  - {turn: 6, match: 'Saved ''office hello'''}
  - {turn: 7, match: 'Using your task ''coffee check'''}
  - {turn: 7, match: 'Using your task ''office hello'''}
  - {turn: 7, match: 'Added steps 1-4'}
  - {turn: 8, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Navigate("office") then 4)
  ::V(4, do Say("hello everyone") then 5)
  ::V(5, end)
  ::nil)
tasks: [coffee check, office hello]
