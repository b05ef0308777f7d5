# The else edge of the if goes to a vertex that does not exist.
P(V(1, if Visible("crate") then 2 else 7),
V(2, do Photo() then 3)
::V(3, end)
::nil)
