# Twelve meters east from the start: the hallway's end wall is 9 m away, so the Move is blocked.
P(V(1, do Move(12, 0, 0, 0.5, 0.5) then 2),
V(2, do Say("made it") then 3)
::V(3, end)
::nil)
