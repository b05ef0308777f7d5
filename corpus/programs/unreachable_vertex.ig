# Vertex 3 is defined, but nothing goes to it.
P(V(1, do Photo() then 2),
V(2, end)
::V(3, do Say("nobody hears this") then 2)
::nil)
