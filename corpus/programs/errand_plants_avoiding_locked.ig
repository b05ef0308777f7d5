# The north-east offices and office 6, for plants; the server room and store cupboard 3 are locked, so
# the errand does not go there.
P(V(1, do Navigate("office 6") then 2),
V(2, do LookFor("plant") -> "plant/office 6" then 3)
::V(3, do Navigate("office 13") then 4)
::V(4, do LookFor("plant") -> "plant/office 13" then 5)
::V(5, do Navigate("office 14") then 6)
::V(6, do LookFor("plant") -> "plant/office 14" then 7)
::V(7, do Navigate("home") then 8)
::V(8, do Say("A plant in {which plant = yes}; none in {which plant = no}") then 9)
::V(9, do Say("I did not go into the server room or store cupboard 3: they are locked") then 10)
::V(10, end)
::nil)
