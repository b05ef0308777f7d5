# A number too large to be a float.
P(V(1, do Wait(1e999) then 2),
V(2, end)
::nil)
