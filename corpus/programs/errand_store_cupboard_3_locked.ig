P(V(1, do Navigate("Daniel's office") then 2),
V(2, do Ask("Daniel", "Is the parcel yours?", ["yes", "no"]) -> "parcel/Daniel" then 3)
::V(3, do Navigate("store cupboard 3") then 4)
::V(4, do Navigate("home") then 5)
::V(5, do Say("Daniel said {parcel/Daniel}, and it is in store cupboard 3") then 6)
::V(6, end)
::nil)
