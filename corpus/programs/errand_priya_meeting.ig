P(V(1, do Navigate("Priya's office") then 2),
V(2, do Ask("Priya", "Can you make the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Priya" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("meeting/Priya", "yes") then 5 else 6)
::V(5, do Say("Priya can make the meeting") then 7)
::V(6, do Say("Priya cannot make the meeting") then 7)
::V(7, do Say("Priya said {meeting/Priya}") then 8)
::V(8, end)
::nil)
