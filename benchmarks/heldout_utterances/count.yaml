# held-out counts, repeats and "at each" - unrolled copies, one step per thing counted
cases:
  - text: snap two photos please
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: say hello three times
    category: count
    status: complete
    program: |
      P(V(1, do Say("hello") then 2),
      V(2, do Say("hello") then 3)
      ::V(3, do Say("hello") then 4)
      ::V(4, end)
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
  - text: head to the office, the hallway and the storeroom and say all clear in each room
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("office") then 2),
      V(2, do Say("all clear") then 3)
      ::V(3, do Navigate("hallway") then 4)
      ::V(4, do Say("all clear") then 5)
      ::V(5, do Navigate("storeroom") then 6)
      ::V(6, do Say("all clear") then 7)
      ::V(7, end)
      ::nil)
  - text: go forward one metre and turn right, and do that four times
    category: count
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 4)
      ::V(4, do Move(0, 0, -1.5708, 0.5, 0.5) then 5)
      ::V(5, do Move(1, 0, 0, 0.5, 0.5) then 6)
      ::V(6, do Move(0, 0, -1.5708, 0.5, 0.5) then 7)
      ::V(7, do Move(1, 0, 0, 0.5, 0.5) then 8)
      ::V(8, do Move(0, 0, -1.5708, 0.5, 0.5) then 9)
      ::V(9, end)
      ::nil)
  - text: say ready, then take a photo, and do it two more times
    category: count
    status: complete
    program: |
      P(V(1, do Say("ready") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Say("ready") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Say("ready") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: go to the dock and back to the hallway, then do that again
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("charging dock") then 2),
      V(2, do Navigate("hallway") then 3)
      ::V(3, do Navigate("charging dock") then 4)
      ::V(4, do Navigate("hallway") then 5)
      ::V(5, end)
      ::nil)
  - text: go to the barista and the coffee maker and say good morning at each one
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("barista") then 2),
      V(2, do Say("good morning") then 3)
      ::V(3, do Navigate("coffee machine") then 4)
      ::V(4, do Say("good morning") then 5)
      ::V(5, end)
      ::nil)
  - text: back up a foot. and again
    category: count
    status: complete
    program: |
      P(V(1, do Move(-0.3048, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(-0.3048, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: say cheese and take a picture, and repeat that three times
    category: count
    status: complete
    program: |
      P(V(1, do Say("cheese") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Say("cheese") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, do Say("cheese") then 6)
      ::V(6, do Photo() then 7)
      ::V(7, end)
      ::nil)
  - text: drive over to the red cone, then the blue cone, and take a photo at every one
    category: count
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("red cone") then 2),
      V(2, do Photo() then 3)
      ::V(3, do Navigate("blue cone") then 4)
      ::V(4, do Photo() then 5)
      ::V(5, end)
      ::nil)
  - text: Take 3 pictures, then wait 10 secs
    category: count
    status: complete
    program: |
      P(V(1, do Photo() then 2),
      V(2, do Photo() then 3)
      ::V(3, do Photo() then 4)
      ::V(4, do Wait(10) then 5)
      ::V(5, end)
      ::nil)
