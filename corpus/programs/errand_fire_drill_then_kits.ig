# Three parts: ask Hannah, check the two north meeting rooms for a kit, come back and report.
P(V(1, do Navigate("Hannah's office") then 2),
V(2, do Ask("Hannah", "Did you hear the fire drill?", ["yes", "no"]) -> "drill/Hannah" then 3)
::V(3, do Navigate("meeting room 3") then 4)
::V(4, do LookFor("first-aid kit") -> "kit/meeting room 3" then 5)
::V(5, do Navigate("meeting room 4") then 6)
::V(6, do LookFor("first-aid kit") -> "kit/meeting room 4" then 7)
::V(7, do Navigate("home") then 8)
::V(8, do Say("Hannah heard the fire drill: {drill/Hannah}") then 9)
::V(9, do Say("Kits missing from {which kit = no}") then 10)
::V(10, if Is("kit/meeting room 4", "no") then 11 else 12)
::V(11, do Say("Please put a first-aid kit in the boardroom") then 12)
::V(12, end)
::nil)
