# "twice" repeats the saved task; the say after it is one more step, not part of the task.
name: could you do hop twice and then say all good
tags: [reuse, act_use_task, twice, polite]
world: office
turns:
  - "move forward half a metre"
  - "take a picture"
  - "save this as hop"
  - "could you do hop twice and then say all good"
  - "done"
replies:
  - {turn: 3, match: 'Saved ''hop'''}
  - {turn: 4, match: 'Using your task ''hop'''}
  - {turn: 4, match: 'say "all good"'}
program: |
  P(V(1, do Move(0.5, 0, 0, 0.5, 0.5) then 2),
  V(2, do Photo() then 3)
  ::V(3, do Move(0.5, 0, 0, 0.5, 0.5) then 4)
  ::V(4, do Photo() then 5)
  ::V(5, do Say("all good") then 6)
  ::V(6, end)
  ::nil)
tasks: [hop]
