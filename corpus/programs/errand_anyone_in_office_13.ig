P(V(1, do Navigate("office 13") then 2),
V(2, do LookFor("person") -> "person/office 13" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("person/office 13", "yes") then 5 else 6)
::V(5, do Say("Someone is in office 13") then 7)
::V(6, do Say("Nobody is in office 13") then 7)
::V(7, do Say("Is anyone in office 13? {person/office 13}") then 8)
::V(8, end)
::nil)
