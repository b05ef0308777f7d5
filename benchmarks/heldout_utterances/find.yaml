# held-out find and search - turning in place until the landmark (by its full name) is seen
cases:
  - text: find the water bottle
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: have a look around for the crate
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: search for the red cone please
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: can you find a bottle of water
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: go to the lab and look for the blue cone
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 3)
      ::V(3, end)
      ::nil)
  - text: find the barista and say good morning
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, do Say("good morning") then 3)
      ::V(3, end)
      ::nil)
  - text: look around for the spade and when you find it take a picture
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: search for the helmets
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("hard hats") then 2),
      V(2, end)
      ::nil)
  - text: um, look for the coffee maker
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("coffee machine") then 2),
      V(2, end)
      ::nil)
  - text: go into the kitchen and find the barista
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 3)
      ::V(3, end)
      ::nil)
  - text: find the box and take a picture of the box
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, do LookAt("crate") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: uh could you look around for the storeroom door
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("door") then 2),
      V(2, end)
      ::nil)
