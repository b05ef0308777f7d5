# self-corrections inside an utterance: the correction replaces what it corrects and the rest is kept
cases:
  - text: drive to the kitchen, sorry, the lab, and say hi
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Say("hi") then 3)
      ::V(3, end)
      ::nil)
  - text: turn left forty, actually make it sixty
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.0472, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go forward two meters, no, one meter, then take a picture
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the storeroom, I mean the office, and take a photo
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: say good morning, or actually say hello, and then turn around
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: turn left, no, right, and then go forward three feet
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0.9144, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: head to the hallway, make that the kitchen, then say lunch time
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("lunch time") then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the barista, sorry, of the crate
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("crate") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: drive forward until you see the red cone, I mean the blue cone, then take a photo
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go forward five feet, sorry, five metres, and turn right
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(5, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: wait ten seconds, no, make it five, and then say ready
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Wait(5) then 2),
      V(2, do Say("ready") then 3)
      ::V(3, end)
      ::nil)
  - text: turn right thirty degrees, actually forty five, then take a picture
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the lab and uh take a photo, no, two photos
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: if you see the barista say hello, I mean good morning, otherwise take a picture
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 4),
      V(2, do Say("good morning") then 3)
      ::V(3, end)
      ::V(4, do Photo() then 3)
      ::nil)
  - text: back up three feet, no, two feet, and then turn left
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: face north, no, south, and take a picture
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Face(-1.5708) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the charging dock, no sorry, the coffee machine, and say coffee please
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("coffee machine") then 2),
      V(2, do Say("coffee please") then 3)
      ::V(3, end)
      ::nil)
  - text: drive until you're within two metres of the crate, actually make that one metre
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "crate") then 2),
      V(2, end)
      ::nil)
  - text: rotate right ninety, or actually a hundred and eighty, then say turned
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, -3.1416, 0.5, 0.5) then 2),
      V(2, do Say("turned") then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture, then go to the hallway, sorry, the storeroom
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Navigate("storeroom") then 3)
      ::V(3, end)
      ::nil)
  - text: turn right sixty, I mean left sixty, and take a photo
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.0472, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go forward 3 feet, er, I mean 4 feet, and say here
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
      V(2, do Say("here") then 3)
      ::V(3, end)
      ::nil)
  - text: head to the lab door, no, the kitchen door, and take a picture
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: say see you later, sorry, say goodbye, and go to the charging dock
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Say("goodbye") then 2),
      V(2, do Navigate("charging dock") then 3)
      ::V(3, end)
      ::nil)
  - text: find the crate, no, the shovel, and take a picture
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go forward until you see the coffee machine, sorry, the barista, and then say one flat white please
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("barista") then 2),
      V(2, do Say("one flat white please") then 3)
      ::V(3, end)
      ::nil)
  - text: turn left a hundred degrees, I mean ninety, and go forward a metre
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: move left two feet, no, right two feet
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, -0.6096, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: go to the office and take a picture facing west, no, east
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Face(0) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: go forward one metre, no, one and a half, then spin around
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(1.5, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 6.2832, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: drive to the storeroom, sorry, to the hallway, and wait thirty seconds
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Wait(30) then 3)
      ::V(3, end)
      ::nil)
  - text: if the blue cone, sorry, the red cone is in view, take a photo
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: take three photos, make that two
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: turn left forty five, actually make it ninety, then drive forward until you reach the kitchen
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen") then 3)
      ::V(3, end)
      ::nil)
  - text: say hello three times, sorry, twice
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen, uh no, the lab, then take a picture of the barista
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do LookAt("barista") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: reverse two feet, I mean two metres, and hang a right
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(-2, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
