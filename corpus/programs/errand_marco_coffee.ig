# Ask Marco whether he would like a coffee; if so, call at the kitchen; then come back and report.
P(V(1, do Navigate("Marco's office") then 2),
V(2, do Ask("Marco", "Would you like a coffee?", ["yes", "no"]) -> "coffee/Marco" then 3)
::V(3, if Is("coffee/Marco", "yes") then 4 else 6)
::V(4, do Navigate("kitchen") then 5)
::V(5, do Say("one coffee for Marco") then 6)
::V(6, do Navigate("home") then 7)
::V(7, do Say("Marco said {coffee/Marco} to a coffee") then 8)
::V(8, end)
::nil)
