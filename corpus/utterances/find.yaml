# find / search / look around for x: turn in place until x is seen, with the full landmark name
cases:
  - text: find the water bottle
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: look around for the crate
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: search for the red cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: can you find the box
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: look around for the spade please
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
  - text: go to the kitchen and find the barista
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 3)
      ::V(3, end)
      ::nil)
  - text: find the blue cone and take a picture
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: find the charging dock and then say found it
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("charging dock") then 2),
      V(2, do Say("found it") then 3)
      ::V(3, end)
      ::nil)
  - text: drive until you find the crate
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: look around for the barista and say good morning
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, do Say("good morning") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the storeroom and search for the shovel, then take a picture
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: um could you like find the coffee machine
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("coffee machine") then 2),
      V(2, end)
      ::nil)
  - text: turn right until you find the barista
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, end)
      ::nil)
  - text: find the lab door
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("lab door") then 2),
      V(2, end)
      ::nil)
  - text: head to the hallway and look around for the red cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 3)
      ::V(3, end)
      ::nil)
  - text: find the crate and then drive forward until you reach the crate
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "crate") then 3)
      ::V(3, end)
      ::nil)
  - text: please search for the hard hats
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("hard hats") then 2),
      V(2, end)
      ::nil)
  - text: find the door
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("door") then 2),
      V(2, end)
      ::nil)
  - text: look around for the office door and take a photo
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("office door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: look around for the kitchen door then head to the kitchen
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("kitchen door") then 2),
      V(2, do Navigate("kitchen") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward three metres and then search for the red cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 3)
      ::V(3, end)
      ::nil)
  - text: first go to the lab, then find the crate, and say got it
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 3)
      ::V(3, do Say("got it") then 4)
      ::V(4, end)
      ::nil)
  - text: go forward until you spot the water bottle
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: every two metres look for the shovel
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
  - text: find the red cone and the blue cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 3)
      ::V(3, end)
      ::nil)
  - text: find the charging dock please
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("charging dock") then 2),
      V(2, end)
      ::nil)
  - text: look around for a bottle of water and then come back to the office
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, do Navigate("office") then 3)
      ::V(3, end)
      ::nil)
  - text: find the box and then say found the box
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, do Say("found the box") then 3)
      ::V(3, end)
      ::nil)
  - text: turn left until you find the shovel
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, end)
      ::nil)
  - text: okay uh search for the barista
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, end)
      ::nil)
  - text: turn around and then look around for the blue cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 3)
      ::V(3, end)
      ::nil)
  - text: find the hard hats, then go to the storeroom
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("hard hats") then 2),
      V(2, do Navigate("storeroom") then 3)
      ::V(3, end)
      ::nil)
  - text: search for the coffee machine and take a picture of the barista
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("coffee machine") then 2),
      V(2, do LookAt("barista") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: so, go to the office, and search for teh water bottle
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("water bottle") then 3)
      ::V(3, end)
      ::nil)
  - text: can u find the spade and say shovel found
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, do Say("shovel found") then 3)
      ::V(3, end)
      ::nil)
  - text: face south, then find the red cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Face(-1.5708) then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 3)
      ::V(3, end)
      ::nil)
