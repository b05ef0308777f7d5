P(V(1, do Navigate("Tom's office") then 2),
V(2, do Ask("Tom", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Tom" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("meeting/Tom", "not here") then 5 else 6)
::V(5, do Say("Tom is not in today") then 7)
::V(6, do Say("Tom said {meeting/Tom}") then 7)
::V(7, end)
::nil)
