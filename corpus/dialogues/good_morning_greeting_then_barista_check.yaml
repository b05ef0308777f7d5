name: good morning greeting then barista check
tags: [act_smalltalk, act_instruction, navigate, if, say, wait]
world: office
turns:
  - "good morning!"
  - "go to the kitchen"
  - "if you see the barista, say good morning, otherwise wait 5 seconds"
  - "lovely, that's all"
replies:
  - {turn: 1, match: '^(?![\s\S]*(Added|Changed|Deleted|Inserted|Replaced|Moved|Undone))'}
  - {turn: 2, match: 'Added step 1: go to the kitchen'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("good morning") then 5)
  ::V(4, do Wait(5) then 5)
  ::V(5, end)
  ::nil)
