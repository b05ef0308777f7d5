# Both edges of the if go to the same vertex: the test changes nothing.
P(V(1, if Visible("red cone") then 2 else 2),
V(2, do Photo() then 3)
::V(3, end)
::nil)
