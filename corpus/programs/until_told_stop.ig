# Forward until the person says stop, then say so.
P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Told("stop") then 2),
V(2, do Say("stopped") then 3)
::V(3, end)
::nil)
