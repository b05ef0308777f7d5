# Priya's snack answer is "fruit", which is not one of yes / no: the robot does not make one up.
P(V(1, do Navigate("Priya's office") then 2),
V(2, do Ask("Priya", "Would you like a snack?", ["yes", "no"]) -> "snack/Priya" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("snack/Priya", "yes") then 5 else 6)
::V(5, do Say("Priya would like a snack") then 7)
::V(6, do Say("No snack for Priya") then 7)
::V(7, end)
::nil)
