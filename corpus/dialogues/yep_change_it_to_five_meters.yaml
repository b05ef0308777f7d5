name: yep change it to five meters
tags: [act_yes_no, act_answer, move]
world: office
turns:
  - "go to the kitchen"
  - "move forward 2 meters"
  - "five meters"
  - "yep change it"
  - "that's it"
replies:
  - {turn: 3, match: '^Should I change step 2 \(move forward 2 m\) to five meters or add move forward 5 m as a new step\?$'}
  - {turn: 4, match: '^Changed step 2: move forward 2 m → move forward 5 m\.'}
program: |
  P(V(1, do Navigate("kitchen") then 2),
  V(2, do Move(5, 0, 0, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
