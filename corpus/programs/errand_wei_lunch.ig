P(V(1, do Navigate("Wei's office") then 2),
V(2, do Ask("Wei", "Will you join us for lunch?", ["yes", "no"]) -> "lunch/Wei" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("lunch/Wei", "no") then 5 else 6)
::V(5, do Say("Wei is not coming to lunch") then 7)
::V(6, do Say("Wei is coming to lunch") then 7)
::V(7, do Say("Wei: {lunch/Wei}") then 8)
::V(8, end)
::nil)
