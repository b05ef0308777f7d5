name: step three is now two metres
tags: [numbering_and_replies, act_answer, hole_distance]
world: office
turns:
  - "go to the lab"
  - "say hi"
  - "move forward"
  - "two metres"
  - "done"
replies:
  - {turn: 3, match: 'How far should I move forward'}
  - {turn: 4, match: 'Step 3 is now: move forward 2 m'}
program: |
  P(V(1, do Navigate("lab") then 2),
  V(2, do Say("hi") then 3)
  ::V(3, do Move(2, 0, 0, 0.5, 0.5) then 4)
  ::V(4, end)
  ::nil)
