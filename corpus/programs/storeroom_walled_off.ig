# The storeroom has no way in: Navigate fails before the robot moves.
P(V(1, do Navigate("storeroom") then 2),
V(2, end)
::nil)
