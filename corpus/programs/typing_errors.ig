# Every kind of typing error at once, each at its own position.
P(V(1, do Mvoe(1, 0, 0, 0.5, 0.5) then 2),
V(2, do Move(1, 0, 0, 0.9, 0.5) until Visble("crate") then 3)
::V(3, if Say("hi") then 4 else 5)
::V(4, do Photo(2) then 5)
::V(5, do Wait("long") then 6)
::V(6, end)
::nil)
