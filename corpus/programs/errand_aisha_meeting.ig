# Go to office 3 (Aisha's), ask about the 3 o'clock meeting, come back and say what she said.
P(V(1, do Navigate("office 3") then 2),
V(2, do Ask("Aisha", "Are you coming to the 3 o'clock meeting?", ["yes", "no"]) -> "meeting/Aisha" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("meeting/Aisha", "yes") then 5 else 6)
::V(5, do Say("Aisha is coming") then 7)
::V(6, do Say("Aisha is not coming") then 7)
::V(7, do Say("Aisha answered {meeting/Aisha}") then 8)
::V(8, end)
::nil)
