# "go back to step 9" written by hand: there is no vertex 9.
P(V(1, do Move(0, 0, 1.5708, 0.5, 0.5) then 2),
V(2, do Photo() then 3)
::V(3, goto 9)
::nil)
