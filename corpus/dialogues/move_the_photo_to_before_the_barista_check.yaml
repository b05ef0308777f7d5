name: move the photo to before the barista check
tags: [act_move, photo, if]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say hello, otherwise say nobody is here"
  - "take a photo"
  - "move the photo to before step 2"
  - "that's it"
replies:
  - {turn: 4, match: 'Moved step 5 \(take a photo\) before step 2'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, if Visible("barista") then 4 else 5)
  ::V(4, do Say("hello") then 6)
  ::V(5, do Say("nobody is here") then 6)
  ::V(6, end)
  ::nil)
