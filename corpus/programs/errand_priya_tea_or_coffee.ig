P(V(1, do Navigate("office 1") then 2),
V(2, do Ask("Priya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Priya" then 3)
::V(3, if Is("drink/Priya", "tea") then 4 else 5)
::V(4, do Say("a tea for Priya") then 6)
::V(5, do Say("a coffee for Priya") then 6)
::V(6, do Navigate("home") then 7)
::V(7, do Say("Priya would like {drink/Priya}") then 8)
::V(8, end)
::nil)
