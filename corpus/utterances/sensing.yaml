# conditions: what the camera can check (Visible), reach/within (Stop), obstacles, told, and Asked for what no sensor can tell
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
  - text: if you can see the shovel, take a picture
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: drive forward and when the red cone shows up, stop
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: if the lab door is open go to the lab, otherwise say the door is closed
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the lab door open?") then 2 else 4),
      V(2, do Navigate("lab") then 3)
      ::V(3, end)
      ::V(4, do Say("the door is closed") then 3)
      ::nil)
  - text: if the coffee is hot, say the coffee is ready
    category: sensing
    status: complete
    program: |
      P(V(1, if Asked("is the coffee hot?") then 2 else 3),
      V(2, do Say("the coffee is ready") then 3)
      ::V(3, end)
      ::nil)
  - text: as long as there's a crate ahead, keep turning left
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: if the blue cone is in view take a picture otherwise turn around
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::nil)
  - text: um, if anyone is in the meeting, say sorry to interrupt
    category: sensing
    status: complete
    program: |
      P(V(1, if Asked("is anyone in the meeting?") then 2 else 3),
      V(2, do Say("sorry to interrupt") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen and if the coffee machine is on, say coffee time
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Asked("is the coffee machine on?") then 3 else 4)
      ::V(3, do Say("coffee time") then 4)
      ::V(4, end)
      ::nil)
  - text: drive forward until the water bottle comes into view
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 2),
      V(2, end)
      ::nil)
  - text: if you're next to the crate, say hi
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "crate") then 2 else 3),
      V(2, do Say("hi") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward till you're within one metre of the charging dock
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "charging dock") then 2),
      V(2, end)
      ::nil)
  - text: if the kitchen door is closed, say the kitchen is closed
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the kitchen door closed?") then 2 else 3),
      V(2, do Say("the kitchen is closed") then 3)
      ::V(3, end)
      ::nil)
  - text: unless you can see the barista, wait five seconds
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, end)
      ::V(3, do Wait(5) then 2)
      ::nil)
  - text: if there's an obstacle in front of you turn right, otherwise go forward two metres
    category: sensing
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 4),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 3)
      ::nil)
  - text: drive forward till I say stop
    category: sensing
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  - text: if the lights in the lab are on, take a photo
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("are the lights in the lab on?") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: if the hard hats are visible, say found the hard hats
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("hard hats") then 2 else 3),
      V(2, do Say("found the hard hats") then 3)
      ::V(3, end)
      ::nil)
  - text: if you can't see the red cone, turn left
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 2)
      ::nil)
  - text: if the water bottle is empty, say we need water
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the water bottle empty?") then 2 else 3),
      V(2, do Say("we need water") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward until the blue cone is in sight, then take a picture
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: if you see the spade say shovel
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, do Say("shovel") then 3)
      ::V(3, end)
      ::nil)
  - text: turn right until you notice the crate
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("crate") then 2),
      V(2, end)
      ::nil)
  - text: if the meeting has started, wait ten seconds
    category: sensing
    status: complete
    program: |
      P(V(1, if Asked("has the meeting started?") then 2 else 3),
      V(2, do Wait(10) then 3)
      ::V(3, end)
      ::nil)
  - text: if it is raining outside, say bring an umbrella
    category: sensing
    status: complete
    program: |
      P(V(1, if Asked("is it raining outside?") then 2 else 3),
      V(2, do Say("bring an umbrella") then 3)
      ::V(3, end)
      ::nil)
  - text: go to the storeroom. if the shovel is there, take a picture
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, if Visible("shovel") then 3 else 4)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: if you're at the charging dock say charging
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "charging dock") then 2 else 3),
      V(2, do Say("charging") then 3)
      ::V(3, end)
      ::nil)
  - text: back up until you're two feet away from the crate
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) until Stop(0.6096, "crate") then 2),
      V(2, end)
      ::nil)
  - text: if someone is at the door, say just a moment
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is someone at the door?") then 2 else 3),
      V(2, do Say("just a moment") then 3)
      ::V(3, end)
      ::nil)
  - text: if the barista is busy, wait a minute, otherwise say one latte please
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the barista busy?") then 2 else 4),
      V(2, do Wait(60) then 3)
      ::V(3, end)
      ::V(4, do Say("one latte please") then 3)
      ::nil)
  - text: keep driving until you can see the coffee machine
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("coffee machine") then 2),
      V(2, end)
      ::nil)
  - text: if there's a bottle of water in view take a picture
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 3),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go forward until you hit something
    category: sensing
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: if you spot the barista say morning, otherwise say nobody is here
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 4),
      V(2, do Say("morning") then 3)
      ::V(3, end)
      ::V(4, do Say("nobody is here") then 3)
      ::nil)
  - text: if the crate is ahead of you, turn around
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: if the printer is working, take a picture of the door
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the printer working?") then 2 else 4),
      V(2, do LookAt("door") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: head to the lab, and if the hard hats aren't in view, say the hats are missing
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("hard hats") then 3 else 4)
      ::V(3, end)
      ::V(4, do Say("the hats are missing") then 3)
      ::nil)
