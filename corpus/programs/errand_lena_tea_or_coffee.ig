P(V(1, do Navigate("office 10") then 2),
V(2, do Ask("Lena", "Tea or coffee?", ["tea", "coffee"]) -> "drink/Lena" then 3)
::V(3, if Is("drink/Lena", "coffee") then 4 else 6)
::V(4, do Navigate("coffee machine") then 5)
::V(5, do Say("coffee for Lena") then 6)
::V(6, do Navigate("home") then 7)
::V(7, do Say("Lena asked for {drink/Lena}") then 8)
::V(8, end)
::nil)
