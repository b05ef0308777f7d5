# Patrol between the kitchen and the lab until told "stop" (checked after each trip).
P(V(1, do Navigate("kitchen") then 2),
V(2, do Navigate("lab") then 3)
::V(3, if Told("stop") then 4 else 1)
::V(4, do Say("patrol over") then 5)
::V(5, end)
::nil)
