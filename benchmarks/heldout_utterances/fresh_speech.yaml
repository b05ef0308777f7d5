# Held out: fresh teaching speech (issue 10 coverage wave), never tuned on; scored by benchmarks --only conversation.
cases:
  - text: "okay um so go to the office and if the crate is in view back up two feet, otherwise take a left, and after that find the charging dock"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, if Visible("crate") then 3 else 6)
      ::V(3, do Move(-0.6096, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("charging dock") then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 4)
      ::nil)
  - text: "right, first off face west, then drive until you're two metres from the door, and if the door is open say come on in, otherwise say it's shut. either way come back to the hallway"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(3.1416) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(2, "door") then 3)
      ::V(3, if Asked("is the door open?") then 4 else 7)
      ::V(4, do Say("come on in") then 5)
      ::V(5, do Navigate("hallway") then 6)
      ::V(6, end)
      ::V(7, do Say("it's shut") then 5)
      ::nil)
  - text: "so um keep rotating left while you can't see the barista, then go to the barista and say hiya, then, like, turn around and drive forward three yards"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 7),
      V(2, do Navigate("barista") then 3)
      ::V(3, do Say("hiya") then 4)
      ::V(4, do Move(0, 0, 3.1416, 0.5, 0.5) then 5)
      ::V(5, do Move(2.7432, 0, 0, 0.5, 0.5) then 6)
      ::V(6, end)
      ::V(7, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: "Would you be so kind as to reverse one metre, then do a 360, and if you happen to notice the shovel, take a photo of the shovel. That's all."
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 6.2832, 0.5, 0.5) then 3)
      ::V(3, if Visible("shovel") then 4 else 6)
      ::V(4, do LookAt("shovel") then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: "go to the lab, then turn right, and then if you can't see the hard hats go back to step two, otherwise say found them"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, if Visible("hard hats") then 4 else 6)
      ::V(4, do Say("found them") then 5)
      ::V(5, end)
      ::V(6, goto 2)
      ::nil)
  - text: "uh so go forward like five feet, then um hang a right, drive till you bump into something, and if you can't see the charging dock say where's the dock"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Move(1.524, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 4)
      ::V(4, if Visible("charging dock") then 5 else 6)
      ::V(5, end)
      ::V(6, do Say("where's the dock") then 5)
      ::nil)
  - text: "alright mate, go to the kitchen, and if the coffee machine is free say brilliant, otherwise have a look around for the barista. after that return to the office"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, if Asked("is the coffee machine free?") then 3 else 6)
      ::V(3, do Say("brilliant") then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::V(6, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 4)
      ::nil)
  - text: "go north 2 meters then untill you see the red cone turn rigth slowly then take 2 pictures"
    category: teaching
    world: office
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Move(2, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, -0.2618, 0.2, 0.2) until Visible("red cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: "carry the water bottle to the office"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I can''t carry'
  - text: "go to the garden and take a picture"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know an? garden here'
  - text: "turn right behind the storeroom"
    category: coverage
    world: office
    status: needs_clarification
    program: null
    questions:
      - '(?i)I don''t know what .behind the storeroom. means'
  - text: "cheers, that was perfect"
    category: coverage
    status: not_understood
    program: null
  - text: "plese go to teh storeroom and sya hello"
    category: coverage
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, end)
      ::nil)
  - text: "keep backing up till i say stop"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  - text: "take a left and keep going till something stops you"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "rotate a hundred and twenty degrees to the left"
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 2.0944, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: "hey can you take like two pictures facing north"
    category: count
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: "spin to the left, and then do it again"
    category: count
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 6.2832, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "keep going forward slowly as long as the water bottle is in sight"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.2, 0.2) then 1)
      ::V(3, end)
      ::nil)
  - text: "while you can't see the lab door keep turning right quickly"
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("lab door") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.7, 3) then 1)
      ::nil)
  - text: "if the hard hats are in view, say hats spotted, otherwise say no hats"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Visible("hard hats") then 2 else 4),
      V(2, do Say("hats spotted") then 3)
      ::V(3, end)
      ::V(4, do Say("no hats") then 3)
      ::nil)
  - text: "turn around if the office door's locked"
    category: sensing
    world: office
    status: complete
    program: |
      P(V(1, if Asked("is the office door locked?") then 2 else 3),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: "reverse a metre and a half, um, no, just one metre, and say beep beep"
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Say("beep beep") then 3)
      ::V(3, end)
      ::nil)
  - text: "say excuse me, then go through the lab door, sorry, the kitchen door"
    category: inner_correction
    world: office
    status: complete
    program: |
      P(V(1, do Say("excuse me") then 2),
      V(2, do Navigate("kitchen door") then 3)
      ::V(3, end)
      ::nil)
  - text: "snap a photo facing east, or actually facing south"
    category: inner_correction
    status: complete
    program: |
      P(V(1, do Face(-1.5708) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: "face north, then take a picture of the charging dock"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do LookAt("charging dock") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: "back up two feet and send me a photo of the crate"
    category: aimed_photo
    world: office
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do LookAt("crate") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: "try to find the red cone"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("red cone") then 2),
      V(2, end)
      ::nil)
  - text: "turn around, then look around for the coffee machine"
    category: find
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("coffee machine") then 3)
      ::V(3, end)
      ::nil)
