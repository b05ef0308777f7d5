P(V(1, do Navigate("office 11") then 2),
V(2, do Ask("Ben", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Ben" then 3)
::V(3, do Navigate("home") then 4)
::V(4, do Say("Ben heard the fire drill: {drill/Ben}") then 5)
::V(5, end)
::nil)
