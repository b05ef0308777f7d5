# "the door check" names the steps the saved task added (steps 2-3), not the storeroom door.
name: after the door check say all clear
tags: [reuse, act_use_task, task_as_place]
world: office
turns:
  - "go to the lab door"
  - "take a photo"
  - "save this as door check"
  - "say starting the round"
  - "do the door check"
  - "go to the charging dock"
  - "after the door check, say all clear"
  - "done"
replies:
  - {turn: 5, match: 'Using your task ''door check'''}
  - {turn: 5, match: 'Added steps 2-3'}
  - {turn: 7, match: 'Inserted after step 3: say "all clear"'}
program: |
  P(V(1, do Say("starting the round") then 2),
  V(2, do Navigate("lab door") then 3)
  ::V(3, do Photo() then 4)
  ::V(4, do Say("all clear") then 5)
  ::V(5, do Navigate("charging dock") then 6)
  ::V(6, end)
  ::nil)
tasks: [door check]
