P(V(1, do Navigate("office 3") then 2),
V(2, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 3" then 3)
::V(3, do Navigate("office 2") then 4)
::V(4, do Ask("", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/office 2" then 5)
::V(5, do Navigate("home") then 6)
::V(6, do Say("{each lunch}") then 7)
::V(7, end)
::nil)
