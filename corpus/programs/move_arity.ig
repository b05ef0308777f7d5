# Move takes five arguments (dx, dy, dtheta, v, w); Say takes one.
P(V(1, do Move(1, 0, 0) then 2),
V(2, do Say() then 3)
::V(3, end)
::nil)
