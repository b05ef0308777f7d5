name: skip the lab we do not need it
tags: [act_delete, navigate]
world: office
turns:
  - "go to the kitchen"
  - "then go to the lab"
  - "then go to the office"
  - "say see you"
  - "skip the lab, we don't need it"
  - "that's the task, thanks"
replies:
  - {turn: 5, match: 'Deleted step 2 \(go to the lab\)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Navigate("office") then 3)
  ::V(3, do Say("see you") then 4)
  ::V(4, end)
  ::nil)
