P(V(1, do Navigate("design studio") then 2),
V(2, do Ask("Leo", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Leo" then 3)
::V(3, do Ask("Maya", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Maya" then 4)
::V(4, do Ask("Jun", "Would you like tea or coffee?", ["tea", "coffee"]) -> "drink/Jun" then 5)
::V(5, do Navigate("home") then 6)
::V(6, do Say("Tea for {which drink = tea}, coffee for {which drink = coffee}") then 7)
::V(7, do Say("{each drink}") then 8)
::V(8, end)
::nil)
