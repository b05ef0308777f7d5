# The shovel is in the lab, behind the hallway wall: turning never shows it.
P(V(1, do Move(0, 0, 0.2618, 0.5, 0.5) until Visible("shovel") then 2),
V(2, do Photo() then 3)
::V(3, end)
::nil)
