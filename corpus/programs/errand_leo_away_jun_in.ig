P(V(1, do Navigate("design lab") then 2),
V(2, do Ask("Leo", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Leo" then 3)
::V(3, do Ask("Jun", "Are you coming to lunch?", ["yes", "no"]) -> "lunch/Jun" then 4)
::V(4, do Navigate("home") then 5)
::V(5, do Say("Leo: {lunch/Leo}, Jun: {lunch/Jun}") then 6)
::V(6, end)
::nil)
