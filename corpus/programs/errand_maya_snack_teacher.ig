P(V(1, do Navigate("Maya's lab") then 2),
V(2, do Ask("Maya", "Which snack would you like?", ["fruit", "crisps", "chocolate"]) -> "snack/Maya" then 3)
::V(3, do Navigate("home") then 4)
::V(4, do Say("Maya would like {snack/Maya}") then 5)
::V(5, end)
::nil)
