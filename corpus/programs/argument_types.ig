# A string where a number goes, and a number where a string goes.
P(V(1, do Move("far", 0, 0, 0.5, 0.5) then 2),
V(2, do Say(42) then 3)
::V(3, if Visible(3) then 4 else 4)
::V(4, end)
::nil)
