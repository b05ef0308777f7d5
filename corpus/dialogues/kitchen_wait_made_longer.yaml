name: kitchen wait made longer
tags: [act_correct, navigate, wait, say]
world: office
turns:
  - "go to the kitchen, then wait 5 seconds"
  - "hmm make it 10 seconds"
  - "then say coffee time"
  - "that's the whole task"
replies:
  - {turn: 2, match: 'Changed step 2: wait 5 s → wait 10 s'}
  - {turn: 3, match: 'Added step 3: say "coffee time"'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, do Say("coffee time") then 4)
  ::V(4, end)
  ::nil)
