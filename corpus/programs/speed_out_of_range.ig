# w is at most 3.0 rad/s and v at most 0.7 m/s.
P(V(1, do Move(0, 0, 6.2832, 0.5, 3.5) then 2),
V(2, do Move(1, 0, 0, -0.1, 0.5) then 3)
::V(3, end)
::nil)
