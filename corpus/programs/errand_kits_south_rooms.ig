# The rooms off the south side of the corridors, west to east: first-aid kits?
P(V(1, do Navigate("kitchen") then 2),
V(2, do LookFor("first-aid kit") -> "kit/kitchen" then 3)
::V(3, do Navigate("store cupboard 1") then 4)
::V(4, do LookFor("first-aid kit") -> "kit/store cupboard 1" then 5)
::V(5, do Navigate("store cupboard 2") then 6)
::V(6, do LookFor("first-aid kit") -> "kit/store cupboard 2" then 7)
::V(7, do Navigate("print room") then 8)
::V(8, do LookFor("first-aid kit") -> "kit/print room" then 9)
::V(9, do Navigate("home") then 10)
::V(10, do Say("A first-aid kit in {which kit = yes}; none in {which kit = no}") then 11)
::V(11, end)
::nil)
