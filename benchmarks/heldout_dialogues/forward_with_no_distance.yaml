name: forward with no distance
tags: [act_instruction, act_answer, act_finish]
world: office
turns:
  - "move forward"
  - "um like two meters"
  - "then turn left"
  - "ok done now"
replies:
  - {turn: 1, match: 'How far'}
  - {turn: 2, match: 'Step 1 is now: move forward 2 m'}
  - {turn: 3, match: 'Added step 2'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(2, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
