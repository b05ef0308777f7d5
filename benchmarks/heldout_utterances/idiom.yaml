# held-out moving idioms - reversing, hooking and hanging turns, degrees, as far as you can, spin around once
cases:
  - text: reverse three feet
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.9144, 0, 0, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: back it up like two feet and then hang a right
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.6096, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, -1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: ok keep reversing until i say stop
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
      V(2, end)
      ::nil)
  - text: hook a left and then go forward five metres
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
      V(2, do Move(5, 0, 0, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: rotate forty-five degrees to the right please
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -0.7854, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: move thirty degrees left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 0.5236, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: turn right seventy
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.2217, 0.5, 0.5) then 2),
      V(2, end)
      ::nil)
  - text: drive till you can't go any further, then take a left
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: go forward and when you get to the door snap a photo
    category: idiom
    world: office
    status: complete
    program: |
      P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "door") then 2),
      V(2, do Photo() then 3)
      ::V(3, end)
      ::nil)
  - text: spin around once, slowly
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, 6.2832, 0.2, 0.2) then 2),
      V(2, end)
      ::nil)
  - text: take a right, then keep going until you're blocked
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(0, 0, -1.5708, 0.5, 0.5) then 2),
      V(2, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 3)
      ::V(3, end)
      ::nil)
  - text: Could you reverse eighteen inches and then hang a left?
    category: idiom
    status: complete
    program: |
      P(V(1, do Move(-0.4572, 0, 0, 0.5, 0.5) then 2),
      V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
      ::V(3, end)
      ::nil)
