# counts and 'each': N pictures, say x N times, take a picture at each place, repeats
cases:
  - text: take two pictures
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: go to the kitchen and the lab and take a picture at each
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: snap three photos please
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, end)
      ::nil)
  - text: go to the office, the lab and the storeroom and take a photo in each room
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("storeroom") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: head to the kitchen and the hallway and say hi at every one
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("hi") then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, do Say("hi") then 5)
      ::V(5, end)
      ::nil)
  - text: say beep twice
    category: count
    status: complete
    program: |
      P(V(1, do Say("beep") then 2),
      V(2, do Say("beep") then 3)
      ::V(3, end)
      ::nil)
  - text: go forward a metre four times
    category: count
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
      ::V(5, end)
      ::nil)
  - text: go to the lab and take a photo, then repeat that three times
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("lab") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: turn right and take a picture, then do it two more times
    category: count
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Move(0, 0, -1.5708, 0.5, 0.5) then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: go to the kitchen and the storeroom and say hello in each
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, do Navigate("storeroom") then 4)
      ::V(4, do Say("hello") then 5)
      ::V(5, end)
      ::nil)
  - text: say good morning twice and then take three pictures
    category: count
    status: complete
    program: |
      P(V(1, do Say("good morning") then 2),
      V(2, do Say("good morning") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: head to the kitchen, the lab, and the office and snap a picture at every one
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("lab") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Navigate("office") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: go to the hallway and take five pictures
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: wait two seconds and take a picture, and do that three times
    category: count
    status: complete
    program: |
      P(V(1, do Wait(2) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Wait(2) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Wait(2) then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: spin around twice
    category: count
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 6.2832, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go to the lab and the kitchen and at each one say hi and take a photo
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Say("hi") then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("kitchen") then 5)
      ::V(5, do Say("hi") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: take three pics then go to the storeroom
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Navigate("storeroom") then 5)
      ::V(5, end)
      ::nil)
  - text: say ready two times
    category: count
    status: complete
    program: |
      P(V(1, do Say("ready") then 2),
      V(2, do Say("ready") then 3)
      ::V(3, end)
      ::nil)
  - text: just take one picture
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, end)
      ::nil)
  - text: go forward two feet, then do that again
    category: count
    status: complete
    program: |
      P(V(1, do Move(0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0.6096, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: turn right ninety degrees, four times
    category: count
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
      ::V(5, end)
      ::nil)
  - text: go to the kitchen door and the lab door and take a picture at each
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("kitchen door") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("lab door") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: say cheese and take a picture, then do it once more
    category: count
    status: complete
    program: |
      P(V(1, do Say("cheese") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Say("cheese") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: take six pictures
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: uh say hi three times then go to the office
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Say("hi") then 2),
      V(2, do Say("hi") then 3)
      ::V(3, do Say("hi") then 4)
      ::V(4, do Navigate("office") then 5)
      ::V(5, end)
      ::nil)
  - text: go to the storeroom and the hallway and at each of them say all clear
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("storeroom") then 2),
      V(2, do Say("all clear") then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, do Say("all clear") then 5)
      ::V(5, end)
      ::nil)
  - text: could you take ten photos
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, do Photo() then 7)
      ::V(7, do Photo() then 8)
      ::V(8, do Photo() then 9)
      ::V(9, do Photo() then 10)
      ::V(10, do Photo() then 11)
      ::V(11, end)
      ::nil)
  - text: go forward one meter and turn left, and repeat that four times
    category: count
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, 1.5708, 0.5, 0.5) then 5)
      ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
      ::V(6, do Move(0, 0, 1.5708, 0.5, 0.5) then 7)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
      ::V(8, do Move(0, 0, 1.5708, 0.5, 0.5) then 9)
      ::V(9, end)
      ::nil)
  - text: go to the barista and the coffee machine and take a picture at each one
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("barista") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("coffee machine") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: take a photo facing north, then do that again
    category: count
    status: complete
    program: |
      P(V(1, do Face(1.5708) then 2),
      V(2, do Photo() then 3)
      ::V(3, do Face(1.5708) then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: say testing three times, then take two photos
    category: count
    status: complete
    program: |
      P(V(1, do Say("testing") then 2),
      V(2, do Say("testing") then 3)
      ::V(3, do Say("testing") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Photo() then 6)
      ::V(6, end)
      ::nil)
  - text: go to the lab, then to the kitchen, then to the office, and say hello in every room
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("lab") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, do Navigate("kitchen") then 4)
      ::V(4, do Say("hello") then 5)
      ::V(5, do Navigate("office") then 6)
      ::V(6, do Say("hello") then 7)
      ::V(7, end)
      ::nil)
  - text: say bye bye four times
    category: count
    status: complete
    program: |
      P(V(1, do Say("bye bye") then 2),
      V(2, do Say("bye bye") then 3)
      ::V(3, do Say("bye bye") then 4)
      ::V(4, do Say("bye bye") then 5)
      ::V(5, end)
      ::nil)
  - text: back up one foot three times
    category: count
    status: complete
    program: |
      P(V(1, do Move(-0.3048, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(-0.3048, 0, 0, 0.5, 0.5) then 3)
      ::V(3, do Move(-0.3048, 0, 0, 0.5, 0.5) then 4)
      ::V(4, end)
      ::nil)
