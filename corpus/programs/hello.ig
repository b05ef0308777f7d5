P(V(1, do Say("Hello world!") then 2), V(2, end)::nil)
