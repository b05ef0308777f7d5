# Vertex ids are integers.
P(V(1, do Say("one") then 1.5),
V(1.5, end)
::nil)
