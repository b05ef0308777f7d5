# No sensor tells whether the door is open: the robot asks.
P(V(1, if Asked("is the door open?") then 2 else 4),
V(2, do Say("it is open") then 3)
::V(3, end)
::V(4, do Say("it is closed") then 3)
::nil)
