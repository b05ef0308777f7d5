name: patrol saved then dock trip
tags: [act_instruction, act_save, act_finish]
world: office
turns:
  - "go to the hallway"
  - "take a photo"
  - "go to the lab"
  - "take a photo"
  - "save this as patrol"
  - "go to the charging dock"
  - "that's it"
replies:
  - {turn: 5, match: 'Saved ''patrol'''}
  - {turn: 6, match: 'Added step 1'}
  - {turn: 7, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("charging dock") then 2),
  V(2, end)
  ::nil)
tasks: [patrol]
