name: lower case what can you do without question mark
tags: [act_help, navigate, wait]
world: office
turns:
  - "what can you do"
  - "ok go to the lab door"
  - "then wait 5 seconds"
  - "that's all there is"
replies:
  - {turn: 1, match: 'I can move, turn, face a direction, go to a place, say something, take a picture and wait'}
  - {turn: 2, match: 'Added step 1: go to the lab door'}
  - {turn: 3, match: 'Added step 2: wait 5 s'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("lab door") then 2),
  V(2, do Wait(5) then 3)
  ::V(3, end)
  ::nil)
