# The closing parenthesis of P( is missing.
P(V(1, do Say("hi") then 2),
V(2, end)
::nil
