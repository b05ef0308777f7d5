name: greeting moved after the trip
tags: [act_instruction, act_move, act_finish]
world: office
turns:
  - "say good morning"
  - "go to the office"
  - "wait 2 seconds"
  - "put step 1 after step 2"
  - "that's the task"
replies:
  - {turn: 4, match: 'Moved step 1 \(say "good morning"\) after step 2'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("office") then 2),
  V(2, do Say("good morning") then 3)
  ::V(3, do Wait(2) then 4)
  ::V(4, end)
  ::nil)
