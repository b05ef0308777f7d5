# A vertex that goes to itself forever.
P(V(1, do Say("ready") then 2),
V(2, goto 2)
::nil)
