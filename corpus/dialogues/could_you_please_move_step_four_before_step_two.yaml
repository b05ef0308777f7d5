name: could you please move step four before step two
tags: [act_move, say, polite]
world: office
turns:
  - "Please go forward 1 metre."
  - "Please turn right."
  - "Please go forward 1 metre."
  - "Please say checkpoint."
  - "Could you please move step 4 so it comes before step 2?"
  - "Thank you, that's the whole task."
replies:
  - {turn: 5, match: 'Moved step 4 \(say "checkpoint"\) before step 2'}
program: |
  P(V(1, do Move(1, 0, 0, 0.5, 0.5) then 2),
  V(2, do Say("checkpoint") then 3)
  ::V(3, do Move(0, 0, -1.5708, 0.5, 0.5) then 4)
  ::V(4, do Move(1, 0, 0, 0.5, 0.5) then 5)
  ::V(5, end)
  ::nil)
