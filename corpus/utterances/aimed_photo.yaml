# aimed photos: a picture of a landmark turns to it first (LookAt then Photo); a plain picture stays Photo()
cases:
  - text: snap a pic of the red cone
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: head to the kitchen and take a photo of the coffee machine
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do LookAt("coffee machine") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: could you take a photo of the crate please
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the box
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: send me a picture of the hard hats
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("hard hats") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: snap a photo of the spade
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("shovel") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the storeroom and take a picture of the shovel
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do LookAt("shovel") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: go to the lab and take a pic of the blue cone, then come back to the hallway
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do LookAt("blue cone") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::nil)
  - text: take a picture of the water bottle and send it to me
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("water bottle") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: um take a photo of a bottle of water
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("water bottle") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take pictures of the red cone and the blue cone
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do LookAt("blue cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: take a picture of the charging dock
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("charging dock") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: drive to the office and snap an image of the door
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do LookAt("door") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: if you see the shovel, take a picture of the shovel, otherwise say no shovel
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 5),
      V(2, do LookAt("shovel") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::V(5, do Say("no shovel") then 4)
      ::nil)
  - text: turn left and take a picture of the crate
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do LookAt("crate") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: please take a photo of the lab door
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("lab door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the kitchen door and then go to the kitchen
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("kitchen door") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("kitchen") then 4)
      ::V(4, end)
      ::nil)
  - text: go to the coffee machine and take a picture of the barista
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("coffee machine") then 2),
      V(2, do LookAt("barista") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: send me a photo of the office door
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("office door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the blue cone, then take a picture of the red cone
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("blue cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do LookAt("red cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: go forward two metres and take a photo of the charging dock
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, do LookAt("charging dock") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: take a picture of the barista and say cheese
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("barista") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Say("cheese") then 4)
      ::V(4, end)
      ::nil)
  - text: say cheese and take a photo of the barista
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Say("cheese") then 2),
      V(2, do LookAt("barista") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: take an image of the water bottle
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("water bottle") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: head to the hallway, take a picture of the red cone and come back to the office
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do LookAt("red cone") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::nil)
  - text: go to the lab, take a picture facing east, then take a picture of the blue cone
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Face(0) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do LookAt("blue cone") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: turn around and snap a picture of the barista
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, do LookAt("barista") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: go to the kitchen and if the barista is there take a picture of the barista
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 5)
      ::V(3, do LookAt("barista") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: take a photo of the red cone and then back up three feet
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Move(-0.9144, 0, 0, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
  - text: go to the office, and take a picture of the office door
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do LookAt("office door") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: could you please send me a picture of the spade
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("shovel") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: uh so take a picture of the hard hats, and um, then a picture of the crate
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("hard hats") then 2),
      V(2, do Photo() then 3)
      ::V(3, do LookAt("crate") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: drive forward until you see the coffee machine and take a photo of the coffee machine
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("coffee machine") then 2),
      V(2, do LookAt("coffee machine") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: go to the storeroom and send me an image of the hard hats
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do LookAt("hard hats") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: turn right ninety degrees and take a pic
    category: aimed_photo
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
