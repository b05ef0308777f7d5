# held-out self-corrections inside an utterance - the correction replaces what it corrects and the rest is kept
cases:
  - text: go to the kitchen, sorry, i mean the lab, and say hi
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Say("hi") then 3)
      ::V(3, end)
      ::nil)
  - text: turn right forty, actually make it sixty
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.0472, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive forward three meters, no wait, two meters, then take a picture
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: head to the office, er, the storeroom I mean, and wait there for ten seconds
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Wait(10) then 3)
      ::V(3, end)
      ::nil)
  - text: say good morning, or actually say good afternoon, and then go to the hallway
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Say("good afternoon") then 2),
      V(2, do Navigate("hallway") then 3)
      ::V(3, end)
      ::nil)
  - text: take a picture of the red cone, no, the blue cone, then come back to the hallway
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do LookAt("blue cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, end)
      ::nil)
  - text: turn right, I mean left, and go forward a metre
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: face north, make that east, and snap a photo
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: if you see the barista - sorry, the crate - take a picture
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go forward until you reach the red cone, I mean the blue one, then turn around
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "blue cone") then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: say hello three times, no, twice, and then head over to the lab
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, end)
      ::nil)
  - text: Rotate 20 degrees to the left - sorry, 25 - and then drive forward 1.5 m
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.4363, 0.5, 0.5) then 2),
      V(2, do Move(1.5, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
