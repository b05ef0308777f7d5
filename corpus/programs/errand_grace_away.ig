P(V(1, do Navigate("office 8") then 2),
V(2, do Ask("Grace", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Grace" then 3)
::V(3, do Navigate("home") then 4)
::V(4, do Say("Grace: {drink/Grace}") then 5)
::V(5, end)
::nil)
