P(V(1, do Navigate("Daniel's office") then 2),
V(2, do Ask("Daniel", "Is the parcel at reception yours?", ["yes", "no"]) -> "parcel/Daniel" then 3)
::V(3, do Navigate("home") then 4)
::V(4, if Is("parcel/Daniel", "yes") then 5 else 6)
::V(5, do Say("The parcel is Daniel's") then 7)
::V(6, do Say("The parcel is not Daniel's") then 7)
::V(7, do Say("Daniel said {parcel/Daniel}") then 8)
::V(8, end)
::nil)
