name: get rid of the wait
tags: [act_instruction, act_delete, act_finish]
world: office
turns:
  - "go to the coffee machine"
  - "wait 3 seconds"
  - "say coffee is ready"
  - "actually get rid of the wait"
  - "thats it"
replies:
  - {turn: 1, match: 'go to the coffee machine'}
  - {turn: 4, match: 'Deleted step 2 \(wait 3 s\)'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Say("coffee is ready") then 3)
  ::V(3, end)
  ::nil)
