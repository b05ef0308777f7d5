name: greeting and how are you
tags: [act_instruction, act_smalltalk, act_finish]
world: office
turns:
  - "hello robot"
  - "how are you today?"
  - "go to the kitchen"
  - "nice job, that's it"
replies:
  - {turn: 1, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 2, match: '(?s)^(?!.*(Added|Changed|Deleted|Replaced|Inserted|Moved) step)'}
  - {turn: 3, match: 'Added step 1'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, end)
  ::nil)
