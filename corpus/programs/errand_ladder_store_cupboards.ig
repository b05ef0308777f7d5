# Every store cupboard, nearest first: 1 and 2; store cupboard 3 is locked and left out, and said.
P(V(1, do Navigate("store cupboard 1") then 2),
V(2, do LookFor("ladder") -> "ladder/store cupboard 1" then 3)
::V(3, do Navigate("store cupboard 2") then 4)
::V(4, do LookFor("ladder") -> "ladder/store cupboard 2" then 5)
::V(5, do Navigate("home") then 6)
::V(6, do Say("The step ladder is in {which ladder = yes}") then 7)
::V(7, do Say("I left out store cupboard 3: it is locked, and I can't open doors") then 8)
::V(8, end)
::nil)
