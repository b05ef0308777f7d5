# "Ask everyone in the design lab which snack they want": the people whose room it is, one Ask each.
P(V(1, do Navigate("design lab") then 2),
V(2, do Ask("Jun", "Which snack would you like?", ["fruit", "crisps", "chocolate"]) -> "snack/Jun" then 3)
::V(3, do Ask("Maya", "Which snack would you like?", ["fruit", "crisps", "chocolate"]) -> "snack/Maya" then 4)
::V(4, do Ask("Leo", "Which snack would you like?", ["fruit", "crisps", "chocolate"]) -> "snack/Leo" then 5)
::V(5, do Navigate("home") then 6)
::V(6, do Say("{each snack}") then 7)
::V(7, do Say("{count snack = fruit} of the {count snack} want fruit") then 8)
::V(8, end)
::nil)
