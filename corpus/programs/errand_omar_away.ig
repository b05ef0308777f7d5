# Office 9 is Omar's; he is away, so the camera sees nobody and the question goes unanswered.
P(V(1, do Navigate("Omar's office") then 2),
V(2, do LookFor("person") -> "anyone/office 9" then 3)
::V(3, do Ask("Omar", "Is the parcel for you?", ["yes", "no"]) -> "parcel/Omar" then 4)
::V(4, do Navigate("home") then 5)
::V(5, do Say("Anyone in office 9: {anyone/office 9}; Omar: {parcel/Omar}") then 6)
::V(6, end)
::nil)
