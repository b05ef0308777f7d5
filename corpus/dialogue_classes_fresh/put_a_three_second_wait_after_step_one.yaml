# "put a wait after" adds a step; no step is changed.
name: put a three second wait after step one
tags: [edits_change_not_add, act_insert, wait, say, photo, navigate, polite]
world: office
turns:
  - "go to the kitchen"
  - "say breakfast is ready"
  - "take a photo"
  - "put a 3 second wait after step 1 please"
  - "done"
replies:
  - {turn: 4, match: 'Inserted after step 1: wait 3 s'}
  - {turn: 4, match: '^(?![\s\S]*(Changed|Replaced))'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Wait(3) then 3)
  ::V(3, do Say("breakfast is ready") then 4)
  ::V(4, do Photo() then 5)
  ::V(5, end)
  ::nil)
