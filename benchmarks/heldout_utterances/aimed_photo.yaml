# held-out aimed photos - a picture of a landmark is LookAt then Photo, a plain picture stays Photo
cases:
  - text: could you take a picture of the barista for me
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("barista") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: snap a photo of the box
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen and take a pic of the coffee maker
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do LookAt("coffee machine") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: take a photo of the hard hats and send it to me
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("hard hats") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: head over to the lab and take an image of the spade
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do LookAt("shovel") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: if you see the water bottle take a picture of the bottle
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 4),
      V(2, do LookAt("water bottle") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: turn around and take a picture
    category: aimed_photo
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the charging dock, then go to the dock
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("charging dock") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("charging dock") then 4)
      ::V(4, end)
      ::nil)
  - text: send me a picture of the storeroom door
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the crate and then one of the red cone
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, do LookAt("red cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: pls take a photo of the barista, then say cheers
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("barista") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Say("cheers") then 4)
      ::V(4, end)
      ::nil)
  - text: Head to the hallway and snap a picture of the red traffic cone, if that's alright
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do LookAt("red cone") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
