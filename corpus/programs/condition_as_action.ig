# Conditions and actions are not interchangeable.
P(V(1, do Visible("crate") then 2),
V(2, do Photo() until Photo() then 3)
::V(3, end)
::nil)
