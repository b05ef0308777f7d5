# Forward until within a meter of the red cone, then wait and take a picture.
P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "red cone") then 2),
V(2, do Wait(2) then 3)
::V(3, do Photo() then 4)
::V(4, end)
::nil)
