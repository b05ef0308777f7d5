# Chocolate is kept in the kitchen: if Sofia wants it, call there on the way back.
P(V(1, do Navigate("Sofia's office") then 2),
V(2, do Ask("Sofia", "Which snack would you like: fruit, crisps or chocolate?", ["fruit", "crisps", "chocolate"]) -> "snack/Sofia" then 3)
::V(3, if Is("snack/Sofia", "chocolate") then 4 else 6)
::V(4, do Navigate("kitchen") then 5)
::V(5, do Say("chocolate for Sofia, from the kitchen") then 6)
::V(6, do Navigate("home") then 7)
::V(7, do Say("Sofia would like {snack/Sofia}") then 8)
::V(8, end)
::nil)
