# The edit changes the distance in the until; the step still drives until it is near the coffee machine.
name: within one metre not two of the coffee machine
tags: [edits_change_not_add, value, do_until, stop_cond, british]
world: office
turns:
  - "go to the kitchen"
  - "drive forward until you're within 2 metres of the coffee machine"
  - "actually within one metre, not two"
  - "done"
replies:
  - {turn: 2, match: 'Added step 2: move forward until I am within 2 m of the coffee machine'}
  - {turn: 3, match: 'move forward until I am within 1 m of the coffee machine'}
  - {turn: 3, match: '^(?![\s\S]*Added)'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(1, 0, 0, 0.5, 0.5) until Stop(1, "coffee machine") then 3)
  ::V(3, end)
  ::nil)
