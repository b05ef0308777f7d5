P(V(1, do Navigate("office 12") then 2),
V(2, do Ask("Hannah", "Did you hear the fire drill this morning?", ["yes", "no"]) -> "drill/Hannah" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("drill/Hannah", "yes") then 5 else 6)
::V(5, do Say("Hannah heard the fire drill") then 7)
::V(6, do Say("Hannah did not hear the fire drill") then 7)
::V(7, do Say("Hannah said {drill/Hannah}") then 8)
::V(8, end)
::nil)
