# A string that runs to the end of the line.
P(V(1, do Say("hello then 2),
V(2, end)
::nil)
