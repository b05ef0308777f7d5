P(V(1, do Navigate("Hannah's office") then 2),
V(2, do Ask("Hannah", "Would you like a cup of tea or coffee?", ["tea", "coffee"]) -> "drink/Hannah" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("drink/Hannah", "tea") then 5 else 6)
::V(5, do Say("Hannah would like a cup of {drink/Hannah}") then 7)
::V(6, do Say("Hannah would rather have {drink/Hannah}") then 7)
::V(7, end)
::nil)
