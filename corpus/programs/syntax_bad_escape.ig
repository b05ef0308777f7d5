# Strings take only the escapes \" \\ \n \t.
P(V(1, do Say("C:\path") then 2),
V(2, end)
::nil)
