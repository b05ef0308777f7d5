name: like three metres maybe
tags: [session, hedge, hole_distance, move]
world: office
turns:
  - "drive forward"
  - "like three metres maybe?"
  - "then turn left"
  - "done"
replies:
  - {turn: 2, match: '^(?![\s\S]*How far should I move forward, or until what)'}
  - {turn: 3, match: 'Added step 2: turn 90° left'}
  - {turn: 4, match: 'Done: that is the whole task'}
program: |
  P(V(1, do Move(3, 0, 0, 0.5, 0.5) then 2),
  V(2, do Move(0, 0, 1.5708, 0.5, 0.5) then 3)
  ::V(3, end)
  ::nil)
