# Every lab, nearest first (design lab, robotics lab), then the print room: which have a printer?
P(V(1, do Navigate("design lab") then 2),
V(2, do LookFor("printer") -> "printer/design lab" then 3)
::V(3, do Navigate("robotics lab") then 4)
::V(4, do LookFor("printer") -> "printer/robotics lab" then 5)
::V(5, do Navigate("print room") then 6)
::V(6, do LookFor("printer") -> "printer/print room" then 7)
::V(7, do Navigate("home") then 8)
::V(8, do Say("Printers in {which printer = yes}; none in {which printer = no}") then 9)
::V(9, end)
::nil)
