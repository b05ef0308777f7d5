P(V(1, do Navigate("office 13") then 2),
V(2, do Ask("", "Is the parcel for you?", ["yes", "no"]) -> "parcel/office 13" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("parcel/office 13", "not here") then 5 else 6)
::V(5, do Say("Nobody was in office 13") then 7)
::V(6, do Say("Office 13 said {parcel/office 13}") then 7)
::V(7, end)
::nil)
