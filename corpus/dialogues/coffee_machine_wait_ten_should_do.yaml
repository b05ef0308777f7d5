name: coffee machine wait ten should do
tags: [act_answer, navigate, wait]
world: office
turns:
  - "go to the coffee machine"
  - "and wait"
  - "ten seconds should do it"
  - "then go to the barista"
  - "we're done here"
replies:
  - {turn: 2, match: 'How long should I wait\?'}
  - {turn: 3, match: 'Step 2 is now: wait 10 s'}
  - {turn: 4, match: 'Added step 3: go to the barista'}
  - {turn: 5, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Navigate("coffee machine") then 2),
  V(2, do Wait(10) then 3)
  ::V(3, do Navigate("barista") then 4)
  ::V(4, end)
  ::nil)
