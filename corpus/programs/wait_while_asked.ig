# "while the door is closed, wait ten seconds, then go to the lab": a loop with a way out.
P(V(1, if Asked("is the door closed?") then 2 else 3),
V(2, do Wait(10) then 1)
::V(3, do Navigate("lab") then 4)
::V(4, end)
::nil)
