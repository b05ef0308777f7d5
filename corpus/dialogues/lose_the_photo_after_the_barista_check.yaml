name: lose the photo after the barista check
tags: [act_delete, photo, if]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say hello, otherwise say nobody is here"
  - "take a photo"
  - "then go to the hallway"
  - "actually lose the photo"
  - "that's it"
replies:
  - {turn: 5, match: 'Deleted step 5 \(take a photo\)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("hello") then 5)
  ::V(4, do Say("nobody is here") then 5)
  ::V(5, do Navigate("hallway") then 6)
  ::V(6, end)
  ::nil)
