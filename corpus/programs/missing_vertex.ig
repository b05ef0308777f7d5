P(V(1, do Say("Hello world!") then 2), nil)
