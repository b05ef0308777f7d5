# held-out conditions - what the camera can check becomes Visible, what no sensor can tell becomes Asked
cases:
  - text: if the barista is around, say good morning
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Say("good morning") then 3)
      ::V(3, end)
      ::nil)
  - text: drive forward and when the red cone shows up take a picture
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: If you can see the shovel take a photo, otherwise turn around.
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::nil)
  - text: go to the kitchen, and if the coffee is ready say coffee is ready
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Asked("is the coffee ready?") then 3 else 4)
      ::V(3, do Say("coffee is ready") then 4)
      ::V(4, end)
      ::nil)
  - text: head to the lab door. if the door is open go into the lab, otherwise say the door is closed
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab door") then 2),
      V(2, if Asked("is the door open?") then 3 else 5)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, end)
      ::V(5, do Say("the door is closed") then 4)
      ::nil)
  - text: as long as there's a crate ahead keep turning left
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: turn until the blue cone is in view
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, end)
      ::nil)
  - text: if anyone's in the meeting, just wait a minute
    category: sensing
    status: complete
    program: |
      P(V(1, if Asked("is anyone in the meeting?") then 2 else 3),
      V(2, do Wait(60) then 3)
      ::V(3, end)
      ::nil)
  - text: go to the lab and if the helmets aren't there say the helmets are missing
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("hard hats") then 3 else 4)
      ::V(3, end)
      ::V(4, do Say("the helmets are missing") then 3)
      ::nil)
  - text: keep going forward until you notice the water bottle, then stop
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: if you spot the spade take a picture. either way come back to the hallway
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, end)
      ::nil)
  - text: unless the barista is there, snap a photo
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, end)
      ::V(3, do Photo() then 2)
      ::nil)
