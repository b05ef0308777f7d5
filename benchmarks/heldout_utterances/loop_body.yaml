# held-out while-loops whose body is the action said in or after the condition (turning steps ±0.2618, driving steps 1 m)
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
  - text: um so while the blue cone is in view just drive forward, ok?
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("blue cone") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: as long as you cant see the box, keep rotating to the right please
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("crate") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you don't see the coffee machine, turn slowly to the left
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("coffee machine") then 2 else 3),
      V(2, end)
      ::V(3, do Move(0, 0, 0.2618, 0.2, 0.2) then 1)
      ::nil)
  - text: keep rotating right as long as the red cone isn't in view, then snap a picture
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("red cone") then 2 else 4),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: go to the hallway and then, er, while you can see the crate keep reversing
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, do Navigate("hallway") then 2),
      V(2, if Visible("crate") then 3 else 4)
      ::V(3, do Move(-1, 0, 0, 0.5, 0.5) then 2)
      ::V(4, end)
      ::nil)
  - text: while the barista's in sight keep taking photos
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("barista") then 2 else 3),
      V(2, do Photo() then 1)
      ::V(3, end)
      ::nil)
  - text: as long as the hard hats are visible drive forward slowly
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("hard hats") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.2, 0.2) then 1)
      ::V(3, end)
      ::nil)
  - text: keep turning right while you still can't spot the charger, and after that go to the dock
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("charging dock") then 2 else 4),
      V(2, do Navigate("charging dock") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, -0.2618, 0.5, 0.5) then 1)
      ::nil)
  - text: while you can see landmark three keep going forward
    category: loop_body
    status: complete
    program: |
      P(V(1, if Visible("landmark[3]") then 2 else 3),
      V(2, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::V(3, end)
      ::nil)
  - text: uhh while you're not next to the spade keep driving forward
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Stop(0.5, "shovel") then 2 else 3),
      V(2, end)
      ::V(3, do Move(1, 0, 0, 0.5, 0.5) then 1)
      ::nil)
  - text: Rotate anticlockwise, I mean to the left, for as long as the lab door is out of view, then say there it is
    category: loop_body
    world: office
    status: complete
    program: |
      P(V(1, if Visible("lab door") then 2 else 4),
      V(2, do Say("there it is") then 3)
      ::V(3, end)
      ::V(4, do Move(0, 0, 0.2618, 0.5, 0.5) then 1)
      ::nil)
