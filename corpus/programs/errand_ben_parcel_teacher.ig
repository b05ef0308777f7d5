P(V(1, do Navigate("Ben's office") then 2),
V(2, do Ask("Ben", "Is this parcel yours?", ["yes", "no"]) -> "parcel/Ben" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("parcel/Ben", "no") then 5 else 6)
::V(5, do Say("Ben says it is not his") then 7)
::V(6, do Say("Ben says it is his") then 7)
::V(7, do Say("Ben: {parcel/Ben}") then 8)
::V(8, end)
::nil)
