# The server room is locked: the run fails at the Navigate, saying why, and never looks round.
P(V(1, do Say("I will check the server room for a first-aid kit") then 2),
V(2, do Navigate("server room") then 3)
::V(3, do LookFor("first-aid kit") -> "kit/server room" then 4)
::V(4, do Navigate("home") then 5)
::V(5, do Say("Server room: {kit/server room}") then 6)
::V(6, end)
::nil)
