name: a meter shy of the coffee machine
tags: [do_until, stop_cond]
world: office
turns:
  - "drive forward until you are one meter shy of the coffee machine"
  - "done"
replies:
  - {turn: 1, match: 'Added step 1: move forward until I am within 1 m of the coffee machine\.'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "coffee machine") then 2),
  V(2, end)
  ::nil)
