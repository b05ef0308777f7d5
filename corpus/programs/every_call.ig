# Every action and condition of the TurtleBot signature, once.
P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(0.5, "crate") then 2),
V(2, do Say("hello") then 3)
::V(3, do Photo() then 4)
::V(4, do Navigate("kitchen") until Obstacle(0.5) then 5)
::V(5, do Face(1.5708) until Told("stop") then 6)
::V(6, if Asked("is the door open?") then 7 else 8)
::V(7, do Wait(2) then 8)
::V(8, if Visible("barista") then 9 else 10)
::V(9, goto 10)
::V(10, end)
::nil)
