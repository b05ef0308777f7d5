# Everyone in the design lab about the parcel, then look round the lab for its printer and kit.
P(V(1, do Navigate("design lab") then 2),
V(2, do Ask("Jun", "Are you expecting a parcel?", ["yes", "no"]) -> "parcel/Jun" then 3)
::V(3, do Ask("Maya", "Are you expecting a parcel?", ["yes", "no"]) -> "parcel/Maya" then 4)
::V(4, do Ask("Leo", "Are you expecting a parcel?", ["yes", "no"]) -> "parcel/Leo" then 5)
::V(5, do LookFor("printer") -> "printer/design lab" then 6)
::V(6, do LookFor("first-aid kit") -> "kit/design lab" then 7)
::V(7, do Navigate("home") then 8)
::V(8, do Say("The parcel is for {which parcel = yes}") then 9)
::V(9, do Say("Design lab: printer {printer/design lab}, first-aid kit {kit/design lab}") then 10)
::V(10, end)
::nil)
