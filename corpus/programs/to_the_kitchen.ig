# Navigate goes round the hallway wall and through the kitchen door.
P(V(1, do Navigate("kitchen") then 2),
V(2, do Photo() then 3)
::V(3, end)
::nil)
