P(V(1, do Navigate("office 5") then 2),
V(2, do Ask("", "Which snack would you like?", ["fruit", "crisps", "chocolate"]) -> "snack/office 5" then 3)
::V(3, do Navigate("home") then 4)
::V(4, do Say("Office 5 would like {snack/office 5}") then 5)
::V(5, end)
::nil)
