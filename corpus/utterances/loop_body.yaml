# while / as-long-as loops that keep their bodies (turning steps, driving steps, other actions)
cases:
  - text: keep turning left while you can't see the barista
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while the blue cone is in view, drive forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: so like, as long as you can't spot the red cone, keep rotating to the right
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you can still see the shovel keep driving forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: keep going forward as long as the water bottle is in view please
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: while the box isn't in sight, keep turning left, then take a picture
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: could you keep rotating left while the charging dock is not in view, and then say found it
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("charging dock") then 2 else 4),
      V(2, do Say("found it") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you dont see the hard hats rotate right
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("hard hats") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: um as long as the barista is in view keep moving forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: while you're not at the kitchen door, drive forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "kitchen door") then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: as long as you haven't reached the lab, keep going forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "lab") then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: while the red cone is visible, keep backing up
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: okay so while you can see the spade, keep turning right
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: keep rotating to the left as long as the blue cone's not in view and then go to the blue cone
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 4),
      V(2, do Navigate("blue cone") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: as long as there's a crate ahead of you, keep turning left
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: as long as you're not next to the coffee machine, keep driving forward. then say coffee time
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "coffee machine") then 2 else 4),
      V(2, do Say("coffee time") then 3)
      ::V(3, end)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: keep moving forward slowly while the door is not in view
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("door") then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.2, 0.2) then 1)
      ::nil)
  - text: go to the hallway and while you don't see the red cone keep turning left
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, if Visible("red cone") then 3 else 4)
      ::V(3, end)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) then 2)
      ::nil)
  - text: uh while the barista is around, keep saying hello
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Say("hello") then 1)
      ::V(3, end)
      ::nil)
  - text: as long as the hard hats are in view keep taking pictures
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("hard hats") then 2 else 3),
      V(2, do Photo() then 1)
      ::V(3, end)
      ::nil)
  - text: while there's something in front of you, keep turning right
    category: loop_body
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 3),
      V(2, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: keep rotating right while you cant see the office door
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("office door") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while the lab door isnt visible keep turning to the left, after that head to the lab
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("lab door") then 2 else 4),
      V(2, do Navigate("lab") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: rotate left as long as the water bottle is out of sight
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("water bottle") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you can see the shovel, back up
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("shovel") then 2 else 3),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: keep turning while you can't see the barista
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: first face north, then while you don't see the crate keep driving forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, if Visible("crate") then 3 else 4)
      ::V(3, end)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 2)
      ::nil)
  - text: while the blue cone is in view go forward half a meter
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 3),
      V(2, do Move(0.5, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: as long as you can't see the red cone, turn right fifteen degrees
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you're not within two feet of the crate, keep going forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.6096, "crate") then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: while you can't see the coffee machine keep driving forward, then take a photo
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("coffee machine") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: Keep rotating right as long as the barista is not visible. Then say good morning
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 4),
      V(2, do Say("good morning") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you don't see the charging dock, uh, keep, keep turning left
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("charging dock") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: keep turning left until you see the barista
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("barista") then 2),
      V(2, end)
      ::nil)
  - text: keep reversing while the crate is in view
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, do Move(-1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: please keep driving forward as long as nothing is in your way
    category: loop_body
    status: complete
    program: |
      P(V(1, if Obstacle(0.5) then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: turn around, and then as long as the kitchen door is visible, keep moving forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, 3.1416, 0.5, 0.5) then 2),
      V(2, if Visible("kitchen door") then 3 else 4)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, end)
      ::nil)
