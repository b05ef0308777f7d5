name: greeting followed by the check
tags: [reuse, act_use_task, two_tasks, terse]
world: office
turns:
  - "say good morning"
  - "save this as greeting"
  - "go to the office"
  - "take a photo"
  - "save this as check"
  - "the greeting followed by the check"
  - "done"
replies:
  - {turn: 6, match: 'Using your task ''greeting'''}
  - {turn: 6, match: 'Using your task ''check'''}
  - {turn: 6, match: 'Added steps 1-3'}
program: |
  P(V(1, do Say("good morning") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, end)
  ::nil)
tasks: [greeting, check]
