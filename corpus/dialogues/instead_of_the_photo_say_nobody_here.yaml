name: instead of the photo say nobody here
tags: [act_replace, if, photo, say]
world: office
turns:
  - "go to the kitchen"
  - "if you see the barista, say good morning, otherwise take a photo"
  - "go to the office"
  - "instead of the photo, say nobody here"
  - "that's the task"
replies:
  - {turn: 4, match: 'Replaced step 4: take a photo → say "nobody here"'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, if Visible("barista") then 3 else 4)
  ::V(3, do Say("good morning") then 5)
  ::V(4, do Say("nobody here") then 5)
  ::V(5, do Navigate("office") then 6)
  ::V(6, end)
  ::nil)
