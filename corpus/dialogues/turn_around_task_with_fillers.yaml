name: turn around task with fillers
tags: [act_use_task, act_save]
world: office
turns:
  - "um, face north"
  - "uh, then face south"
  - "ok save this as turn around"
  - "go to the office"
  - "um, now turn around"
  - "and take a picture"
  - "that's it"
replies:
  - {turn: 3, match: 'Saved ''turn around'''}
  - {turn: 5, match: 'Using your task ''turn around'''}
  - {turn: 5, match: 'Added steps 2-3'}
  - {turn: 6, match: 'Added step 4: take a photo\.'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Face(1.5708) then 3)
  ::V(3, do Face(-1.5708) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
tasks: [turn around]
