# Who is in? The east offices in the nearest-first order of every office (5, 6, 7, 8, 13, 14),
# leaving out the server room and store cupboard 3, which are locked.
P(V(1, do Navigate("office 5") then 2),
V(2, do LookFor("person") -> "in/office 5" then 3)
::V(3, do Navigate("office 6") then 4)
::V(4, do LookFor("person") -> "in/office 6" then 5)
::V(5, do Navigate("office 7") then 6)
::V(6, do LookFor("person") -> "in/office 7" then 7)
::V(7, do Navigate("office 8") then 8)
::V(8, do LookFor("person") -> "in/office 8" then 9)
::V(9, do Navigate("office 13") then 10)
::V(10, do LookFor("person") -> "in/office 13" then 11)
::V(11, do Navigate("office 14") then 12)
::V(12, do LookFor("person") -> "in/office 14" then 13)
::V(13, do Navigate("home") then 14)
::V(14, do Say("Empty: {which in = no}") then 15)
::V(15, do Say("{count in = yes} of {count in} offices have someone in") then 16)
::V(16, end)
::nil)
