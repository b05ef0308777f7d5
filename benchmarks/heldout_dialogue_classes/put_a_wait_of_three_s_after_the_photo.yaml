# A wait put after the photo is a new step, not a change of the photo.
name: put a wait of three s after the photo
tags: [edits_change_not_add, insert, wait, photo]
world: office
turns:
  - "go to the kitchen"
  - "take a photo"
  - "go to the office"
  - "put a wait of 3 s after the photo"
  - "that's it"
replies:
  - {turn: 4, match: 'Inserted after step 2: wait 3 s'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Photo() then 3)
  ::V(3, do Wait(3) then 4)
  ::V(4, do Navigate("office") then 5)
  ::V(5, end)
  ::nil)
