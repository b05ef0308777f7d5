# The TurtleBot cannot fly; Navigate is misspelt.
P(V(1, do Fly(3) then 2),
V(2, do Navigat("kitchen") then 3)
::V(3, end)
::nil)
