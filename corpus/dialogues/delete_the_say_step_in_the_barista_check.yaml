name: delete the say step in the barista check
tags: [act_ask, act_delete, if, say]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista say hello otherwise say nobody is here"
  - "delete the say step"
  - "the second"
  - "that's the task"
replies:
  - {turn: 3, match: 'Do you mean step 3 \(say "hello"\) or step 4 \(say "nobody is here"\)\?'}
  - {turn: 4, match: 'Deleted step 4 \(say "nobody is here"\)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hello") then 4)
  ::V(4, end)
  ::nil)
