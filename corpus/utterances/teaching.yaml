# long teaching utterances, 3-6 steps, with a loop or a condition and spoken-style noise
cases:
  - text: okay so first head to the lab, then if you can see the crate take a picture, otherwise turn around, and after that go back to the office
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("crate") then 3 else 6)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, 3.1416, 0.5, 0.5) then 4)
      ::nil)
  - text: alright um so go forward two metres, turn left, and then keep driving until you see the blue cone, then take a photo
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Visible("blue cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: so what I want is, go to the kitchen, if the coffee is hot say the coffee is ready, otherwise wait a minute, and after that come back to the office
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Asked("is the coffee hot?") then 3 else 6)
      ::V(3, do Say("the coffee is ready") then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::V(6, do Wait(60) then 4)
      ::nil)
  - text: uh first turn around, then while you can't see the barista keep rotating left, then say hi, and go to the coffee machine
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, if Visible("barista") then 3 else 6)
      ::V(3, do Say("hi") then 4)
      ::V(4, do Navigate("coffee machine") then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, 0.2618, 0.5, 0.5) then 2)
      ::nil)
  - text: okay so go to the storeroom, take a picture of the shovel, and if you see the hard hats, say hard hats found. after that head back to the hallway
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do LookAt("shovel") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, if Visible("hard hats") then 5 else 6)
      ::V(5, do Say("hard hats found") then 6)
      ::V(6, do Navigate("hallway") then 7)
      ::V(7, end)
      ::nil)
  - text: so um go forward until you hit the wall, then turn right, go forward three feet, and if the red cone is in view take a picture
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(0.9144, 0, 0, 0.5, 0.5) then 4)
      ::V(4, if Visible("red cone") then 5 else 6)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: first face north. then drive forward until you're within one metre of the charging dock. if the door is open say the door is open, otherwise say the door is closed. then stop.
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "charging dock") then 3)
      ::V(3, if Asked("is the door open?") then 4 else 6)
      ::V(4, do Say("the door is open") then 5)
      ::V(5, end)
      ::V(6, do Say("the door is closed") then 5)
      ::nil)
  - text: ok um, go to the hallway, and like while you can see the red cone keep backing up, then turn left and say all clear
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, if Visible("red cone") then 3 else 4)
      ::V(3, do Move(-1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
      ::V(5, do Say("all clear") then 6)
      ::V(6, end)
      ::nil)
  - text: so first, go to the office door, then if the office door is locked say nobody is home, otherwise go to the office and take a picture
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office door") then 2),
      V(2, if Asked("is the office door locked?") then 3 else 5)
      ::V(3, do Say("nobody is home") then 4)
      ::V(4, end)
      ::V(5, do Navigate("office") then 6)
      ::V(6, do Photo() then 4)
      ::nil)
  - text: hey robot, um, drive forward a metre, then if there's an obstacle turn right, otherwise keep going forward until you see the crate. after that take a picture of the crate
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, if Obstacle(0.5) then 3 else 7)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::V(4, do LookAt("crate") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) until Visible("crate") then 4)
      ::nil)
  - text: okay listen, go to the kitchen. while the barista isn't in view, keep turning left. then say one cappuccino please. after that head back to the lab.
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 6)
      ::V(3, do Say("one cappuccino please") then 4)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, 0.2618, 0.5, 0.5) then 2)
      ::nil)
  - text: so, um, turn right forty five degrees, go forward two feet, and if you can see the spade, take a picture, otherwise start over
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
      ::V(3, if Visible("shovel") then 4 else 6)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, goto 1)
      ::nil)
  - text: um so drive forward until you're blocked, then turn around, and while you don't see the blue cone keep going forward, and then take a picture
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, if Visible("blue cone") then 4 else 6)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::nil)
  - text: could you please go to the lab, and if the lights are on, take a picture. after that go to the office and say lab checked
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Asked("are the lights on?") then 3 else 4)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, do Say("lab checked") then 6)
      ::V(6, end)
      ::nil)
  - text: right so go to the kitchen door, wait five seconds, and if the kitchen door is open go to the kitchen, otherwise say let me in. either way, take a picture
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen door") then 2),
      V(2, do Wait(5) then 3)
      ::V(3, if Asked("is the kitchen door open?") then 4 else 7)
      ::V(4, do Navigate("kitchen") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::V(7, do Say("let me in") then 5)
      ::nil)
  - text: first, turn left ninety. second, go forward until you reach the red cone. third, if you see the barista say hello, otherwise say hello anyone. that's it.
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "red cone") then 3)
      ::V(3, if Visible("barista") then 4 else 6)
      ::V(4, do Say("hello") then 5)
      ::V(5, end)
      ::V(6, do Say("hello anyone") then 5)
      ::nil)
  - text: okay so like, go to the hallway, and if you see the red cone, go back to step one, otherwise take a photo
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, if Visible("red cone") then 3 else 4)
      ::V(3, goto 1)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: uh go forward three metres, take a picture, turn right, and if you can't see the crate try again
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::V(4, if Visible("crate") then 5 else 6)
      ::V(5, end)
      ::V(6, goto 1)
      ::nil)
  - text: so first go to the lab, then as long as you can see the blue cone, keep driving forward, then turn around and come back to the lab
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("blue cone") then 3 else 4)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
      ::V(5, do Navigate("lab") then 6)
      ::V(6, end)
      ::nil)
  - text: alright, um, head to the storeroom. if you see the spade take a picture of the spade otherwise say no spade. after that go back to the hallway and say finished
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, if Visible("shovel") then 3 else 8)
      ::V(3, do LookAt("shovel") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("hallway") then 6)
      ::V(6, do Say("finished") then 7)
      ::V(7, end)
      ::V(8, do Say("no spade") then 5)
      ::nil)
  - text: so the task is, go forward until you're two feet from the crate, then if the crate is in view take a photo. After that back up three feet and turn around
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.6096, "crate") then 2),
      V(2, if Visible("crate") then 3 else 4)
      ::V(3, do Photo() then 4)
      ::V(4, do Move(-0.9144, 0, 0, 0.5, 0.5) then 5)
      ::V(5, do Move(0, 0, 3.1416, 0.5, 0.5) then 6)
      ::V(6, end)
      ::nil)
  - text: ok so um go to the office, and uh, if anyone is in the meeting say sorry, otherwise take a picture. then go to the kitchen.
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, if Asked("is anyone in the meeting?") then 3 else 6)
      ::V(3, do Say("sorry") then 4)
      ::V(4, do Navigate("kitchen") then 5)
      ::V(5, end)
      ::V(6, do Photo() then 4)
      ::nil)
  - text: so, first face east, go forward five feet, then keep turning right until you see the door, then take a picture, and then go to the door
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(1.524, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) until Visible("door") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("door") then 6)
      ::V(6, end)
      ::nil)
  - text: um, while you can't see the water bottle, keep rotating left, and then, uh, go to the water bottle and say found it
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 5),
      V(2, do Navigate("water bottle") then 3)
      ::V(3, do Say("found it") then 4)
      ::V(4, end)
      ::V(5, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: hey so I want you to go to the kitchen, and like, if the barista is around say hi, and after that take a picture of the coffee machine and head back to the office
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 4)
      ::V(3, do Say("hi") then 4)
      ::V(4, do LookAt("coffee machine") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Navigate("office") then 7)
      ::V(7, end)
      ::nil)
  - text: so um go to the hallway, take a picture facing north, take a picture facing south, and if the red cone is there say red cone spotted
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Face(1.5708) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Face(-1.5708) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, if Visible("red cone") then 7 else 8)
      ::V(7, do Say("red cone spotted") then 8)
      ::V(8, end)
      ::nil)
  - text: okay so uh, reverse three feet, hang a left, drive as far as you can, and then if you see the barista say excuse me
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 4)
      ::V(4, if Visible("barista") then 5 else 6)
      ::V(5, do Say("excuse me") then 6)
      ::V(6, end)
      ::nil)
  - text: ok so. go forward two metres. if there's something in the way turn left, otherwise turn right. after that, go forward another two metres
    category: teaching
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, if Obstacle(0.5) then 3 else 6)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::V(4, do Move(2, 0, 0, 0.5, 0.5) then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::nil)
  - text: could you um, turn left sixty degrees, then like, while the blue cone is in view keep going forward, and then say arrived
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.0472, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 4)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, do Say("arrived") then 5)
      ::V(5, end)
      ::nil)
  - text: first, spin around once. then, if you can see the barista, say good afternoon, otherwise, go to the kitchen and say good afternoon. after that, take a photo.
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, if Visible("barista") then 3 else 6)
      ::V(3, do Say("good afternoon") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::V(6, do Navigate("kitchen") then 7)
      ::V(7, do Say("good afternoon") then 4)
      ::nil)
  - text: okay um go to the hallway and while there's something in front of you keep turning right, then go forward a metre and take a picture
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, if Obstacle(0.5) then 3 else 4)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 2)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: so uh first back it up two feet, then turn around, then go to the lab, and unless you see the crate, say no crate here
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, if Visible("crate") then 5 else 6)
      ::V(5, end)
      ::V(6, do Say("no crate here") then 5)
      ::nil)
  - text: okay so go to the kitchen, find the barista, and if the barista is busy wait ten seconds, otherwise say one latte please. after that come back to the office
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 3)
      ::V(3, if Asked("is the barista busy?") then 4 else 7)
      ::V(4, do Wait(10) then 5)
      ::V(5, do Navigate("office") then 6)
      ::V(6, end)
      ::V(7, do Say("one latte please") then 5)
      ::nil)
  - text: um so drive forward until I say stop, then hang a right, then go forward until you see the water bottle, and take a picture of the water bottle
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Visible("water bottle") then 4)
      ::V(4, do LookAt("water bottle") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: okay uh, so, go to the lab, and uh as long as the red cone isn't in view keep rotating right, then snap a picture, then come back to the hallway
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("red cone") then 3 else 6)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, -0.2618, 0.5, 0.5) then 2)
      ::nil)
  - text: so for this one go forward four feet, turn left, go forward four feet, turn left, and if you can see the charging dock say home sweet home, otherwise start over
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1.2192, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1.2192, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
      ::V(5, if Visible("charging dock") then 6 else 8)
      ::V(6, do Say("home sweet home") then 7)
      ::V(7, end)
      ::V(8, goto 1)
      ::nil)
  - text: uh could you head to the kitchen, and if the coffee machine is on say the coffee machine is on, otherwise say it is off, and either way come back to the hallway
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Asked("is the coffee machine on?") then 3 else 6)
      ::V(3, do Say("the coffee machine is on") then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::V(6, do Say("it is off") then 4)
      ::nil)
  - text: okay so, um, rotate right thirty degrees, then go forward until you're within half a metre of the blue cone, and then if you see the red cone say two cones
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.5236, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "blue cone") then 3)
      ::V(3, if Visible("red cone") then 4 else 5)
      ::V(4, do Say("two cones") then 5)
      ::V(5, end)
      ::nil)
  - text: so go to the lab, then while you can see the crate keep reversing, and after that turn around and take a picture of the door
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, if Visible("crate") then 3 else 4)
      ::V(3, do Move(-1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
      ::V(5, do LookAt("door") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: ok first take a picture, then go to the storeroom, then if the hard hats are there, say hard hats present, otherwise say the hard hats are missing. after that go to the hallway
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Navigate("storeroom") then 3)
      ::V(3, if Visible("hard hats") then 4 else 7)
      ::V(4, do Say("hard hats present") then 5)
      ::V(5, do Navigate("hallway") then 6)
      ::V(6, end)
      ::V(7, do Say("the hard hats are missing") then 5)
      ::nil)
  - text: alright um go forward 2 meters, then like if you see the blue cone turn left, otherwise turn right. after that keep going forward until you hit the wall
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, if Visible("blue cone") then 3 else 6)
      ::V(3, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::nil)
  - text: 'okay robot, here''s the plan: go to the hallway, snap a photo facing west, and while you''re not within a metre of the red cone drive forward. then say made it'
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Face(3.1416) then 3)
      ::V(3, do Photo() then 4)
      ::V(4, if Stop(1, "red cone") then 5 else 7)
      ::V(5, do Say("made it") then 6)
      ::V(6, end)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::nil)
  - text: uhh so first, like, go to the kitchen? and then if the barista's there, say good morning. after that, go to the lab and take two pictures
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Visible("barista") then 3 else 4)
      ::V(3, do Say("good morning") then 4)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: so, um, I want you to, uh, go forward three feet, no, five feet, and then if you can see the crate take a picture, otherwise go back to step one
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
      V(2, if Visible("crate") then 3 else 5)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::V(5, goto 1)
      ::nil)
  - text: please go to the office and if the door is open say hello. either way, go to the kitchen, and if the barista is around say good morning
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, if Asked("is the door open?") then 3 else 4)
      ::V(3, do Say("hello") then 4)
      ::V(4, do Navigate("kitchen") then 5)
      ::V(5, if Visible("barista") then 6 else 7)
      ::V(6, do Say("good morning") then 7)
      ::V(7, end)
      ::nil)
  - text: ok so first turn east, then go forward until you reach the lab door, and if the lab door is open go to the lab, otherwise say the lab is locked. then come back to the hallway
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(0) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "lab door") then 3)
      ::V(3, if Asked("is the lab door open?") then 4 else 7)
      ::V(4, do Navigate("lab") then 5)
      ::V(5, do Navigate("hallway") then 6)
      ::V(6, end)
      ::V(7, do Say("the lab is locked") then 5)
      ::nil)
  - text: so like, take a left, go straight until you get to the kitchen, and if the coffee is ready say coffee's up, otherwise wait thirty seconds. either way go back to the office afterwards
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen") then 3)
      ::V(3, if Asked("is the coffee ready?") then 4 else 7)
      ::V(4, do Say("coffee's up") then 5)
      ::V(5, do Navigate("office") then 6)
      ::V(6, end)
      ::V(7, do Wait(30) then 5)
      ::nil)
