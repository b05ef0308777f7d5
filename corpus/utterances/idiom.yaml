# moving idioms: reverse / back it up, hook / hang / take a left, degrees as turns, as far as you can, spin around once
cases:
  - text: reverse three feet
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: back it up two feet please
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: keep reversing until I say stop
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  - text: hook a left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: okay now hang a right
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: take a left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate forty degrees to the left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.6981, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move thirty degrees right
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.5236, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn left sixty
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.0472, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive till you can't go any further
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: just keep going until you're blocked
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive forward and when you reach the door take a photo
    category: idiom
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: spin around once
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: hang a left then go forward five feet
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1.524, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: back up a yard
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: back up six inches
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.1524, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: reverse ten feet, slowly
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-3.048, 0, 0, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
  - text: go straight until you hit the wall
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: take a right and then go until you reach the crate
    category: idiom
    world: office
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "crate") then 3)
      ::V(3, end)
      ::nil)
  - text: turn right forty five
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: rotate 120 degrees left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 2.0944, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move 90 degrees to the left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive forward and when you get to the kitchen door say knock knock
    category: idiom
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "kitchen door") then 2),
      V(2, do Say("knock knock") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward and when you see the barista say hi
    category: idiom
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Visible("barista") then 2),
      V(2, do Say("hi") then 3)
      ::V(3, end)
      ::nil)
  - text: spin around once to the right
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -6.2832, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: back up till you bump into something
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, end)
      ::nil)
  - text: quickly hang a left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.7, 3) then 2),
      V(2, end)
      ::nil)
  - text: move ahead 2 metres then hook a right
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: reverse a metre and a half
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-1.5, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn to the right by 20 degrees
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.3491, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive as far as you can and then turn around
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, do Move(0, 0, 3.1416, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: back it up 3 ft and take a pic
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: move two feet to the left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0.6096, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: keep reversing till i say stop then hang a left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: uh, rotate, like, seventy five degrees to the right
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.309, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
