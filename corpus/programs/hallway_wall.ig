# Keep going until the wall: from the start the hallway is clear up to its end wall (x = 10.45).
P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Obstacle(0.5) then 2),
V(2, do Say("wall ahead") then 3)
::V(3, end)
::nil)
