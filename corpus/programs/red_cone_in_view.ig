# From the start the red cone is in view and the crate is hidden by the office wall.
P(V(1, if Visible("red cone") then 2 else 3),
V(2, do Say("I see the red cone") then 3)
::V(3, if Visible("crate") then 4 else 5)
::V(4, do Say("I see the crate") then 6)
::V(5, do Say("no crate") then 6)
::V(6, end)
::nil)
