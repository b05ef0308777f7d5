# "wait 3" is not a vertex content: the actions go inside do ... then.
P(V(1, wait 3),
V(2, end)
::nil)
