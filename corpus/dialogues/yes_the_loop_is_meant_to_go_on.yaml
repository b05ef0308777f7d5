name: yes the loop is meant to go on
tags: [act_yes_no, act_finish, goto, warning]
world: office
turns:
  - "go forward one meter, turn left, take a picture, then go back to step one"
  - "that's all"
  - "yeah that's right"
replies:
  - {turn: 2, match: '^Step 1 repeats forever unless you tell me to stop — is that what you want\?$'}
  - {turn: 3, match: '^Done: that is the whole task \(4 steps\)\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, do Photo() then 4)
  ::V(4, goto 1)
  ::nil)
