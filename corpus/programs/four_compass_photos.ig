# Pictures facing north, east, south and west.
P(V(1, do Face(1.5708) then 2),
V(2, do Photo() then 3)
::V(3, do Face(0) then 4)
::V(4, do Photo() then 5)
::V(5, do Face(-1.5708) then 6)
::V(6, do Photo() then 7)
::V(7, do Face(3.1416) then 8)
::V(8, do Photo() then 9)
::V(9, end)
::nil)
