# Two vertices share id 2: defined(vs) fails.
P(V(1, do Say("one") then 2),
V(2, do Say("two") then 3)
::V(2, do Say("two again") then 3)
::V(3, end)
::nil)
