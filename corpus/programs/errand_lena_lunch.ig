P(V(1, do Navigate("Lena's office") then 2),
V(2, do Ask("Lena", "Are you free for lunch?", ["yes", "no"]) -> "lunch/Lena" then 3)
::V(3, if Is("lunch/Lena", "yes") then 4 else 5)
::V(4, do Say("See you at lunch, Lena") then 5)
::V(5, do Navigate("home") then 6)
::V(6, do Say("Lena is free for lunch: {lunch/Lena}") then 7)
::V(7, end)
::nil)
