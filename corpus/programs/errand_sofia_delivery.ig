P(V(1, do Navigate("office 6") then 2),
V(2, do Ask("Sofia", "Are you expecting a delivery today?", ["yes", "no"]) -> "delivery/Sofia" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("delivery/Sofia", "yes") then 5 else 6)
::V(5, do Say("Sofia is expecting a delivery") then 7)
::V(6, do Say("Sofia is not expecting a delivery") then 7)
::V(7, do Say("Sofia said {delivery/Sofia}") then 8)
::V(8, end)
::nil)
