name: barista hello or nobody
tags: [if, visible, say]
world: office
turns:
  - "if you see the barista say hello, otherwise say nobody is here"
  - "done"
replies:
  - {turn: 1, match: 'Added steps 1\-3: if I see the barista: say "hello"; otherwise: say "nobody is here"\.'}
program: |
  P(V(1, if Visible("barista") then 2 else 3),
  V(2, do Say("hello") then 4)
  ::V(3, do Say("nobody is here") then 4)
  ::V(4, end)
  ::nil)
