# A patrol with no way out: valid, but the checker warns that the loop never ends.
P(V(1, do Navigate("kitchen") then 2),
V(2, do Navigate("lab") then 3)
::V(3, if Visible("crate") then 4 else 1)
::V(4, do Photo() then 1)
::nil)
