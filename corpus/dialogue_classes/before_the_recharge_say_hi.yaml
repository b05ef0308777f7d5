# "the recharge" names the steps the saved task added (steps 2-3).
name: before the recharge say hi
tags: [reuse, act_use_task, task_as_place]
world: office
turns:
  - "go to the charging dock"
  - "wait 10 seconds"
  - "save this as recharge"
  - "go to the office"
  - "recharge"
  - "before the recharge, say hi"
  - "done"
replies:
  - {turn: 5, match: 'Using your task ''recharge'''}
  - {turn: 5, match: 'Added steps 2-3'}
  - {turn: 6, match: 'Inserted before step 2: say "hi"'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("hi") then 3)
  ::V(3, do Navigate("charging dock") then 4)
  ::V(4, do Wait(10) then 5)
  ::V(5, end)
  ::nil)
tasks: [recharge]
