# The saved task is used in the middle of a sentence of ordinary steps.
name: lab then the greeting then a photo
tags: [reuse, act_use_task, task_in_sentence]
world: office
turns:
  - "say good morning"
  - "wait 2 seconds"
  - "save this as greeting"
  - "go to the lab, do the greeting and then take a photo"
  - "that's it"
replies:
  - {turn: 3, match: 'Saved ''greeting'''}
  - {turn: 4, match: 'Using your task ''greeting'''}
  - {turn: 4, match: 'Added steps 1-4'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [greeting]
