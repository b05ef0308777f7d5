# held-out teaching utterances - 3 to 6 steps said in one go, each with a loop or a condition, in spoken style
cases:
  - text: alright, first head to the lab. if the blue cone is there, say found it, otherwise turn around. after that go back to the hallway and wait ten seconds
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("blue cone") then 3 else 7)
      ::V(3, do Say("found it") then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, do Wait(10) then 6)
      ::V(6, end)
      ::V(7, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
      ::nil)
  - text: ok um so drive forward until you get to the red cone, then turn left, and uh keep going forward as long as you can see the crate, then say all clear
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "red cone") then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, if Visible("crate") then 4 else 5)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::V(5, do Say("all clear") then 6)
      ::V(6, end)
      ::nil)
  - text: so the idea is, go to the charging dock, wait thirty seconds, and if the door is open go to the storeroom, otherwise say the storeroom is locked. that's it
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("charging dock") then 2),
      V(2, do Wait(30) then 3)
      ::V(3, if Asked("is the door open?") then 4 else 6)
      ::V(4, do Navigate("storeroom") then 5)
      ::V(5, end)
      ::V(6, do Say("the storeroom is locked") then 5)
      ::nil)
  - text: hey robot, could you go to the office, take a photo, and then, if you see the crate, say there's a crate here. after that head back to the kitchen
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Photo() then 3)
      ::V(3, if Visible("crate") then 4 else 5)
      ::V(4, do Say("there's a crate here") then 5)
      ::V(5, do Navigate("kitchen") then 6)
      ::V(6, end)
      ::nil)
  - text: okay, go forward a metre, turn left, and if you can see the water bottle take a picture, otherwise go back to step 1 ok
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, if Visible("water bottle") then 4 else 6)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, goto 1)
      ::nil)
  - text: um okay. go to the hallway. then keep turning right until you see the red cone. if the barista is around say hello, otherwise take a picture. and then you're done
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("red cone") then 3)
      ::V(3, if Visible("barista") then 4 else 6)
      ::V(4, do Say("hello") then 5)
      ::V(5, end)
      ::V(6, do Photo() then 5)
      ::nil)
  - text: go to the kitchen and if the coffee machine is on say coffee time, otherwise take a picture of the coffee machine, and after that come back to the office
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Asked("is the coffee machine on?") then 3 else 6)
      ::V(3, do Say("coffee time") then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::V(6, do LookAt("coffee machine") then 7)
      ::V(7, do Photo() then 4)
      ::nil)
  - text: right, so, first reverse two feet, then while the blue cone is in view drive forward slowly, and once that's done turn around and take a picture
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 4)
      ::V(3, do Move(1, 0, 0, 0.2, 0.2) then 2)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: go to the lab. if you see the shovel, stop. otherwise take a picture, then head to the storeroom
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("shovel") then 3 else 4)
      ::V(3, end)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("storeroom") then 6)
      ::V(6, end)
      ::nil)
  - text: okay listen. go forward one metre, turn left, and if you spot the red cone take a photo. do that three times
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, if Visible("red cone") then 4 else 5)
      ::V(4, do Photo() then 5)
      ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
      ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 7)
      ::V(7, if Visible("red cone") then 8 else 9)
      ::V(8, do Photo() then 9)
      ::V(9, do Move(1, 0, 0, 0.5, 0.5) then 10)
      ::V(10, do Move(0, 0, 1.5708, 0.5, 0.5) then 11)
      ::V(11, if Visible("red cone") then 12 else 13)
      ::V(12, do Photo() then 13)
      ::V(13, end)
      ::nil)
  - text: right then, pop over to the kitchen, have a look round for the barista, and if the coffee's hot say lovely, otherwise say i'll come back later. cheers
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 3)
      ::V(3, if Asked("is the coffee hot?") then 4 else 6)
      ::V(4, do Say("lovely") then 5)
      ::V(5, end)
      ::V(6, do Say("i'll come back later") then 5)
      ::nil)
  - text: go forward until you're about a metre shy of the crate, then turn right, and as long as you don't see the water bottle keep rotating right. then snap a photo. that's all
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "crate") then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, if Visible("water bottle") then 4 else 6)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, -0.2618, 0.5, 0.5) then 3)
      ::nil)
  - text: head to the hallway, face east, then keep reversing until I say stop. after that, if you can see the red cone say there it is
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Face(0) then 3)
      ::V(3, do Move(-1, 0, 0, 0.5, 0.5) until Told("stop") then 4)
      ::V(4, if Visible("red cone") then 5 else 6)
      ::V(5, do Say("there it is") then 6)
      ::V(6, end)
      ::nil)
  - text: ok so go foward 5 ft, then if u see the barista say hey there, otherwise turn around and go back to step 1
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
      V(2, if Visible("barista") then 3 else 5)
      ::V(3, do Say("hey there") then 4)
      ::V(4, end)
      ::V(5, do Move(0, 0, 3.1416, 0.5, 0.5) then 6)
      ::V(6, goto 1)
      ::nil)
  - text: so yeah um, turn east, go forward 3 metres, and if there's something in the way say excuse me, otherwise keep going until you reach the charging dock. and then that's it, thanks
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(3, 0, 0, 0.5, 0.5) then 3)
      ::V(3, if Obstacle(0.5) then 4 else 6)
      ::V(4, do Say("excuse me") then 5)
      ::V(5, end)
      ::V(6, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "charging dock") then 5)
      ::nil)
