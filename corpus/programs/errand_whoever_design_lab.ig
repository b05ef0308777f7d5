# Ask("", ...): whoever is in the room; in the design lab that is the person nearest the robot.
P(V(1, do Navigate("design lab") then 2),
V(2, do Ask("", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink" then 3)
::V(3, do Navigate("home") then 4)
::V(4, do Say("Someone in the design lab would like {drink}") then 5)
::V(5, end)
::nil)
