# "Check every meeting room for a first-aid kit": one visit per room, nearest first (sim.errands.every).
P(V(1, do Navigate("meeting room 4") then 2),
V(2, do LookFor("first-aid kit") -> "kit/meeting room 4" then 3)
::V(3, do Navigate("meeting room 3") then 4)
::V(4, do LookFor("first-aid kit") -> "kit/meeting room 3" then 5)
::V(5, do Navigate("meeting room 1") then 6)
::V(6, do LookFor("first-aid kit") -> "kit/meeting room 1" then 7)
::V(7, do Navigate("meeting room 2") then 8)
::V(8, do LookFor("first-aid kit") -> "kit/meeting room 2" then 9)
::V(9, do Navigate("home") then 10)
::V(10, do Say("No first-aid kit in {which kit = no}") then 11)
::V(11, do Say("{count kit = yes} of the {count kit} meeting rooms have one") then 12)
::V(12, end)
::nil)
